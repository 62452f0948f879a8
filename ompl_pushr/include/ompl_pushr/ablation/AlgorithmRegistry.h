#ifndef OMPL_PUSHR_ABLATION_ALGORITHM_REGISTRY_H
#define OMPL_PUSHR_ABLATION_ALGORITHM_REGISTRY_H

#include <string>
#include <vector>

#include "ompl_pushr/ablation/AblationAlgorithm.h"

namespace ompl_pushr
{
    /** \brief The algorithms a study can run, by name, in registration order (the tables' row order).
        \code
        AlgorithmRegistry registry = AlgorithmRegistry::standard();
        registry.add(std::make_shared<MyAlgorithm>());  // a sixth algorithm: one class, one line
        \endcode */
    class AlgorithmRegistry
    {
    public:
        /** \brief The paper's five: lc, ta-lc, gp, gp-ca, pushr (Table I's row order). */
        static AlgorithmRegistry standard();

        /** \brief Adds an algorithm; throws std::invalid_argument if its name is empty, not lower-case
            [a-z0-9-], or taken. */
        void add(AblationAlgorithmPtr algorithm);

        /** \brief The algorithm called \e name, or null. */
        AblationAlgorithmPtr find(const std::string &name) const;

        const std::vector<AblationAlgorithmPtr> &algorithms() const { return algorithms_; }

        /** \brief The names, in order. */
        std::vector<std::string> names() const;

    private:
        std::vector<AblationAlgorithmPtr> algorithms_;
    };
}  // namespace ompl_pushr

#endif
