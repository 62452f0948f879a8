#include "ompl_pushr/ablation/AblationAlgorithm.h"

namespace ompl_pushr
{
    const char *toString(ManualAssignment rule)
    {
        return rule == ManualAssignment::Median ? "median" : "file-order";
    }

    std::shared_ptr<const Plan> PlanCache::get(const std::string &key, const std::function<Plan()> &make)
    {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (const auto found = plans_.find(key); found != plans_.end())
                return found->second;
        }
        // Planned outside the lock, so that other scenarios plan meanwhile; the first stored plan wins.
        auto plan = std::make_shared<const Plan>(make());
        std::lock_guard<std::mutex> lock(mutex_);
        return plans_.emplace(key, std::move(plan)).first->second;
    }
}  // namespace ompl_pushr
