#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_SPACE_TIME_A_STAR_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_SPACE_TIME_A_STAR_H

#include <cstdint>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/State.h>

#include "BinTable.h"
#include "HolonomicHeuristic.h"
#include "PlanningTypes.h"
#include "StaticObstacleIndex.h"
#include "PoseCache.h"

namespace ompl_pushr::detail
{
    /** \brief What one low-level search works on. */
    struct LowLevelQuery
    {
        const RobotPlanningModel *robot{nullptr};
        Pose2 start;
        Pose2 goal;
        const StaticObstacleIndex *obstacles{nullptr};
        const HolonomicHeuristic *holonomic{nullptr};  ///< may be null (no obstacles to go around)
        const ConstraintTable *constraints{nullptr};
        const MovingObstacles *moving{nullptr};
        PoseCache *poseCache{nullptr};  ///< may be null; kept across the robot's replans
    };

    enum class LowLevelOutcome
    {
        Found,
        Exhausted,    ///< every reachable cell was expanded: no path under these constraints
        NodeLimit,    ///< CLCBSParameters::lowLevelNodeLimit reached
        Terminated,   ///< the termination condition fired
        GoalBlocked,  ///< a robot planned earlier is parked on the goal for good
        StartBlocked  ///< the start itself violates a constraint or an earlier robot's motion
    };

    struct LowLevelResult
    {
        LowLevelOutcome outcome{LowLevelOutcome::Exhausted};
        AgentPath path;
        std::size_t expansions{0};
    };

    /** \brief Hybrid A* in space-time (x, y, yaw, t) for one robot: CL-CBS's low level.

        Closed-set cells are (x, y) squares of the step length, yaw sectors of one arc step and the
        time step; from the step after the last constraint and the last move of an earlier robot
        nothing depends on time any more, so later times share one layer (this keeps the search as
        small as a static hybrid A* there, where the original kept growing in t). A goal is accepted
        only at a time after which nothing will cover it again. Buffers are reused between calls and
        released when they grew large. */
    class SpaceTimeAStar
    {
    public:
        explicit SpaceTimeAStar(const SearchSettings &settings);
        ~SpaceTimeAStar();
        SpaceTimeAStar(const SpaceTimeAStar &) = delete;
        SpaceTimeAStar &operator=(const SpaceTimeAStar &) = delete;

        LowLevelResult search(const LowLevelQuery &query, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief Whether a motion from \e from during step \e step is valid for the current query
            (obstacles, bounds, constraints, earlier robots). */
        bool motionValid(const PoseFrame &from, const ArcMotion &motion, int step) const;

        /** \brief Whether a motion keeps clear of the static world (obstacles and bounds). */
        bool staticClear(const PoseFrame &from, const ArcMotion &motion) const;

        /** \brief Whether a motion during step \e step keeps clear of the constraints and earlier robots. */
        bool dynamicClear(const PoseFrame &from, const ArcMotion &motion, int step) const;

    private:
        struct Node
        {
            double x, y, yaw, g;
            std::uint32_t parent;
            std::int32_t time;
            std::int8_t motion;  ///< primitive index, kWait, or kStart
            std::int8_t lastTurn;
            std::int8_t lastGear;  ///< gear of the last driving motion, 0 = none yet
        };
        struct OpenEntry
        {
            double f, g;
            std::uint32_t node;
            bool complete;  ///< f includes the steering-distance term
        };
        static constexpr std::int8_t kWait = 100;
        static constexpr std::int8_t kStart = -1;

        void prepare(const LowLevelQuery &query);
        std::uint64_t keyOf(double x, double y, double yaw, int time) const;
        /** The heuristic without the steering-distance term (cheap), unweighted. */
        double cheapHeuristic(double x, double y, int time) const;
        /** The steering (Reeds-Shepp or Dubins) distance to the goal. */
        double steeringDistance(double x, double y, double yaw, PoseCache::Entry *cached) const;
        bool startValid() const;
        bool tryShot(std::uint32_t nodeIndex, PoseCache::Entry *cached, AgentPath &path);
        AgentPath tracePath(std::uint32_t nodeIndex) const;
        double stepCost(double length, int turn, int gear, int lastTurn, int lastGear) const;
        void releaseBuffers();

        const SearchSettings &settings_;
        const LowLevelQuery *query_{nullptr};
        int lastGoalBlocked_{-1};
        int staticFrom_{1};
        bool goalBlockedForever_{false};

        std::vector<Node> nodes_;
        std::vector<OpenEntry> open_;
        BinTable bins_;
        ompl::base::State *from_{nullptr};
        ompl::base::State *to_{nullptr};
        std::shared_ptr<ompl::base::SE2StateSpace> stateAllocator_;

        std::vector<Pose2> shotPoses_;
        std::vector<ArcMotion> shotMotions_;
    };
}  // namespace ompl_pushr::detail

#endif
