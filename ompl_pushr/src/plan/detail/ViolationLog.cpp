#include "detail/ViolationLog.h"

#include <algorithm>
#include <cmath>

namespace ompl_pushr::plan_check
{
    namespace
    {
        /** Time order, defects without a time (NaN) first. */
        bool earlier(const PlanViolation &a, const PlanViolation &b)
        {
            if (std::isnan(a.time) || std::isnan(b.time))
                return std::isnan(a.time) && !std::isnan(b.time);
            return a.time < b.time;
        }
    }  // namespace

    std::string formatPose(double x, double y, double yaw)
    {
        return formatText("(%.3f, %.3f, %.3f)", x, y, yaw);
    }

    void ViolationLog::add(PlanViolationKind kind, int robot, double time, std::string what, int otherRobot)
    {
        ++total_;
        ++countByKind_[static_cast<std::size_t>(kind)];
        kept_.push_back({kind, robot, otherRobot, time, std::move(what)});
        if (kept_.size() > 4 * maxReported_ + 64)
            keepEarliest();
    }

    void ViolationLog::keepEarliest()
    {
        std::stable_sort(kept_.begin(), kept_.end(), earlier);
        if (kept_.size() > maxReported_)
            kept_.resize(maxReported_);
    }

    PlanValidationReport ViolationLog::finish(double minRobotDistance)
    {
        keepEarliest();
        PlanValidationReport report;
        report.valid = total_ == 0;
        report.violationCount = total_;
        report.countByKind = countByKind_;
        report.minRobotDistance = minRobotDistance;
        report.details = kept_;
        for (const PlanViolation &violation : kept_)
            report.violations.push_back(violation.describe());
        return report;
    }
}  // namespace ompl_pushr::plan_check
