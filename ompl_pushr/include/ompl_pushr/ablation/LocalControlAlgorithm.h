#ifndef OMPL_PUSHR_ABLATION_LOCAL_CONTROL_ALGORITHM_H
#define OMPL_PUSHR_ABLATION_LOCAL_CONTROL_ALGORITHM_H

#include <string>

#include "ompl_pushr/ablation/AblationAlgorithm.h"

namespace ompl_pushr
{
    /** \brief No global plan: one LocalController per robot, pushing its assigned blocks in order. With
        manual TA this is the paper's LC, with ECBS-TA's assignment TA-LC. Trials end after
        AlgorithmContext::timePerRound simulated seconds per assignment round (50 s if that is 0). */
    class LocalControlAlgorithm : public AblationAlgorithm
    {
    public:
        LocalControlAlgorithm(std::string name, std::string label, AssignmentRule assignment);

        std::string name() const override { return name_; }
        std::string label() const override { return label_; }
        std::string description() const override;
        PreparedAlgorithm prepare(const Scenario &scenario, const AlgorithmContext &context) const override;

        AssignmentRule assignment() const { return assignment_; }

    private:
        std::string name_;
        std::string label_;
        AssignmentRule assignment_;
    };
}  // namespace ompl_pushr

#endif
