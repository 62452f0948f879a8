#ifndef OMPL_PUSHR_PLAN_DETAIL_VIOLATION_LOG_H
#define OMPL_PUSHR_PLAN_DETAIL_VIOLATION_LOG_H

#include <array>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "ompl_pushr/plan/PlanViolation.h"

namespace ompl_pushr::plan_check
{
    /** printf into a std::string (messages are short). */
    template <typename... Values>
    std::string formatText(const char *pattern, Values... values)
    {
        char buffer[320];
        std::snprintf(buffer, sizeof buffer, pattern, values...);
        return buffer;
    }

    /** "(x, y, yaw)" with three decimals. */
    std::string formatPose(double x, double y, double yaw);

    /** Collects violations in any order and reports the earliest few in time order, counting all. Memory stays
        bounded however many there are: only a multiple of the reported number is kept between trims. */
    class ViolationLog
    {
    public:
        explicit ViolationLog(std::size_t maxReported) : maxReported_(maxReported) {}

        void add(PlanViolationKind kind, int robot, double time, std::string what, int otherRobot = -1);

        /** Violations added so far. */
        std::size_t count() const { return total_; }

        /** The report: valid iff nothing was added; violations in time order (those without a time first). */
        PlanValidationReport finish(double minRobotDistance);

    private:
        void keepEarliest();

        std::size_t maxReported_;
        std::vector<PlanViolation> kept_;
        std::array<std::size_t, kPlanViolationKindCount> countByKind_{};
        std::size_t total_{0};
    };
}  // namespace ompl_pushr::plan_check

#endif
