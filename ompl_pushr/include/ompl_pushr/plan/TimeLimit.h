#ifndef OMPL_PUSHR_PLAN_TIME_LIMIT_H
#define OMPL_PUSHR_PLAN_TIME_LIMIT_H

#include <ompl/base/PlannerTerminationCondition.h>

namespace ompl_pushr
{
    /** \brief Time limits of this many seconds (about 31 years) or more, infinity included, mean "no
        limit". OMPL's timedPlannerTerminationCondition adds the limit to the clock in 64-bit
        nanoseconds, which wraps beyond about 9.2e9 s and then fires at once. */
    constexpr double kUnlimitedSeconds = 1e9;

    /** \brief Whether \e seconds is so large that it means no limit (see kUnlimitedSeconds). */
    inline bool isUnlimited(double seconds)
    {
        return seconds >= kUnlimitedSeconds;
    }

    /** \brief The termination condition of a wall-clock limit of \e seconds, counted from now, that
        saturates instead of overflowing: at or above kUnlimitedSeconds it never fires; at or below
        zero (or NaN) it has fired already. Use it instead of ob::timedPlannerTerminationCondition
        wherever the limit comes from a user. */
    ompl::base::PlannerTerminationCondition timeLimitCondition(double seconds);
}  // namespace ompl_pushr

#endif
