#include "ompl_pushr/ablation/AlgorithmRegistry.h"

#include <algorithm>
#include <stdexcept>

#include "ompl_pushr/ablation/LocalControlAlgorithm.h"
#include "ompl_pushr/ablation/PlanAndTrackAlgorithm.h"

namespace ompl_pushr
{
    AlgorithmRegistry AlgorithmRegistry::standard()
    {
        AlgorithmRegistry registry;
        registry.add(std::make_shared<LocalControlAlgorithm>("lc", "LC", AssignmentRule::Manual));
        registry.add(std::make_shared<LocalControlAlgorithm>("ta-lc", "TA-LC", AssignmentRule::Optimal));
        registry.add(std::make_shared<PlanAndTrackAlgorithm>("gp", "GP", AssignmentRule::Manual, false));
        registry.add(std::make_shared<PlanAndTrackAlgorithm>("gp-ca", "GP-CA", AssignmentRule::Manual, true));
        registry.add(std::make_shared<PlanAndTrackAlgorithm>("pushr", "PuSHR", AssignmentRule::Optimal, true));
        return registry;
    }

    void AlgorithmRegistry::add(AblationAlgorithmPtr algorithm)
    {
        if (!algorithm)
            throw std::invalid_argument("AlgorithmRegistry: null algorithm");
        const std::string name = algorithm->name();
        const bool wellFormed =
            !name.empty() &&
            std::all_of(name.begin(), name.end(),
                        [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
        if (!wellFormed)
            throw std::invalid_argument("AlgorithmRegistry: algorithm name '" + name + "' is not lower-case [a-z0-9-]");
        if (find(name))
            throw std::invalid_argument("AlgorithmRegistry: algorithm '" + name + "' is registered already");
        algorithms_.push_back(std::move(algorithm));
    }

    AblationAlgorithmPtr AlgorithmRegistry::find(const std::string &name) const
    {
        for (const AblationAlgorithmPtr &algorithm : algorithms_)
            if (algorithm->name() == name)
                return algorithm;
        return nullptr;
    }

    std::vector<std::string> AlgorithmRegistry::names() const
    {
        std::vector<std::string> names;
        for (const AblationAlgorithmPtr &algorithm : algorithms_)
            names.push_back(algorithm->name());
        return names;
    }
}  // namespace ompl_pushr
