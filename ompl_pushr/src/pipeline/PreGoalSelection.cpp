#include "ompl_pushr/pipeline/PreGoalSelection.h"

#include <algorithm>
#include <cmath>

#include "ompl_pushr/pipeline/SegmentPlanners.h"
#include "ompl_pushr/plan/TimeLimit.h"
#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr
{
    namespace ob = ompl::base;

    namespace
    {
        bool preGoalsOverlap(const SegmentRequest &request, const std::vector<std::optional<Pose2>> &contacts,
                             const std::vector<double> &lengths, std::size_t i, std::size_t j)
        {
            const MultiRobotProblem &problem = request.problem;
            return footprintsOverlap(problem.robots[i].footprint, offsetAlongHeading(*contacts[i], -lengths[i]),
                                     problem.robots[j].footprint, offsetAlongHeading(*contacts[j], -lengths[j]));
        }

        /** CL-CBS keeps arrived robots on their goals, so two pre-goals that overlap make the segment
            infeasible even when the contacts do not: shorten the later robot's straight (down to none, the
            contact itself), then the earlier one's, until they are apart. */
        void separatePreGoals(const SegmentRequest &request, const std::vector<std::optional<Pose2>> &contacts,
                              std::vector<double> &lengths, double step)
        {
            step = std::max(step, 1e-3);
            for (std::size_t i = 0; i < lengths.size(); ++i)
                for (std::size_t j = i + 1; j < lengths.size(); ++j)
                {
                    if (!contacts[i] || !contacts[j])
                        continue;
                    for (std::size_t shortened : {j, i})
                        while (preGoalsOverlap(request, contacts, lengths, i, j) && lengths[shortened] > 0.0)
                            lengths[shortened] = std::max(0.0, lengths[shortened] - step);
                }
        }
    }  // namespace

    std::vector<double> selectPreGoals(SegmentRequest &request, const std::vector<std::optional<Pose2>> &contacts,
                                       const PushrPlannerParameters &p, const ob::PlannerTerminationCondition &ptc)
    {
        const std::size_t n = request.problem.robotCount();
        std::vector<double> lengths(n, 0.0);
        for (std::size_t i = 0; i < n; ++i)
            if (contacts[i])
                request.setGoal(i, *contacts[i]);
        if (p.finalStraightLength <= 0.0)
            return lengths;

        std::vector<double> candidates;
        for (double length = p.finalStraightLength; length > p.minFinalStraightLength - 1e-9;
             length -= std::max(p.finalStraightStep, 1e-3))
            candidates.push_back(length);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!contacts[i])
                continue;
            lengths[i] = candidates.front();
            if (candidates.size() == 1)
                continue;
            std::vector<double> durations;
            for (double length : candidates)
            {
                const ob::PlannerTerminationCondition soloPtc =
                    ob::plannerOrTerminationCondition(ptc, timeLimitCondition(p.soloTimeLimit));
                durations.push_back(
                    soloDuration(request, i, offsetAlongHeading(*contacts[i], -length), request.search, soloPtc) +
                    length / request.problem.speed);
                // The longest straight that is already as fast as a straight line allows needs no rivals.
                if (durations.size() == 1 && std::isfinite(durations.front()) &&
                    durations.front() <=
                        distanceXY(request.problem.starts[i], *contacts[i]) / request.problem.speed + p.straightSlack)
                    break;
            }
            const double fastest = *std::min_element(durations.begin(), durations.end());
            if (!std::isfinite(fastest))
                continue;  // the joint search will report why
            for (std::size_t c = 0; c < durations.size(); ++c)
                if (durations[c] <= fastest + p.straightSlack)
                {
                    lengths[i] = candidates[c];
                    break;
                }
        }
        separatePreGoals(request, contacts, lengths, p.finalStraightStep);
        for (std::size_t i = 0; i < n; ++i)
            if (contacts[i])
                request.setGoal(i, offsetAlongHeading(*contacts[i], -lengths[i]));
        return lengths;
    }
}  // namespace ompl_pushr
