#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_PLANNING_CONTEXT_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_PLANNING_CONTEXT_H

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_pushr/multirobot/CLCBSSearch.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "HolonomicHeuristic.h"
#include "PlanningTypes.h"
#include "SpaceTimeAStar.h"
#include "StaticObstacleIndex.h"

namespace ompl_pushr::detail
{
    /** \brief Search statistics summed over all groups. */
    struct SearchStatistics
    {
        std::size_t highLevelExpansions{0};
        std::size_t conflicts{0};
        std::size_t lowLevelExpansions{0};
        std::size_t lowLevelSearches{0};
    };

    /** \brief Everything a multi-robot search over one problem shares: per-robot models, the
        obstacle index, the cached 2-D heuristics (one per goal, built once and reused by every
        replan) and the low-level search with its buffers. */
    class PlanningContext
    {
    public:
        /** \brief Throws ompl::Exception (origin \e who) on a malformed problem or bad parameters. */
        PlanningContext(const MultiRobotProblem &problem, const CLCBSParameters &parameters, const char *who);

        /** \brief Start, goal and pairwise checks, and grid reachability: returns false with the reason
            and a message when the problem is infeasible, or with reason None when a start or goal is
            clear of the obstacles but closer to one than the search keeps (0.2 mm; not plannable, not
            proven infeasible either). */
        bool checkFeasible(InfeasibilityReason &reason, std::string &message);

        /** \brief The agents in planning order split into groups of about \e groupSize (0 = one group
            of everyone in index order). A robot whose start overlaps another's goal goes first, since
            a later robot waits at its start while the earlier ones park for good; robots that must
            go before each other share a group. */
        std::vector<std::vector<int>> planningGroups(unsigned groupSize, bool keepCyclesTogether) const;

        /** \brief The static world with the footprints of \e parkedAtStart robots at their starts as
            extra obstacles (robot-robot inflation included). */
        std::unique_ptr<StaticObstacleIndex> obstaclesWithStarts(const std::vector<int> &parkedAtStart) const;

        /** \brief A low-level query for \e robot (constraints and moving obstacles to be filled in). */
        LowLevelQuery query(int robot, const StaticObstacleIndex &obstacles, const ConstraintTable &constraints,
                            const MovingObstacles &moving);

        /** \brief Forgets the cached static checks of \e robot (its static world changed). */
        void forgetStaticChecks(int robot) { poseCaches_[robot]->forgetStaticChecks(); }

        /** \brief Runs the low level, adding to the statistics. */
        LowLevelResult plan(const LowLevelQuery &query, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief The solution made of one path per robot (all found). */
        MultiRobotSolution assemble(const std::vector<std::shared_ptr<const AgentPath>> &paths) const;

        const MultiRobotProblem &problem() const { return problem_; }
        const SearchSettings &settings() const { return settings_; }
        const RobotPlanningModel &robot(int i) const { return robots_[i]; }
        const StaticObstacleIndex &obstacles() const { return *obstacles_; }
        int robotCount() const { return static_cast<int>(robots_.size()); }
        SearchStatistics &statistics() { return statistics_; }

    private:
        const HolonomicHeuristic *holonomic(int robot);

        const MultiRobotProblem &problem_;
        SearchSettings settings_;
        std::vector<RobotPlanningModel> robots_;
        double queryReach_{0.0};
        std::unique_ptr<StaticObstacleIndex> obstacles_;
        std::vector<std::unique_ptr<HolonomicHeuristic>> holonomic_;
        std::vector<std::unique_ptr<PoseCache>> poseCaches_;
        std::unique_ptr<SpaceTimeAStar> lowLevel_;
        SearchStatistics statistics_;
    };

    /** \brief Throws ompl::Exception (origin \e who) unless the problem is well formed. */
    void checkProblem(const MultiRobotProblem &problem, const char *who);
}  // namespace ompl_pushr::detail

#endif
