#ifndef OMPL_PUSHR_PLAN_DETAIL_MOTION_MODEL_H
#define OMPL_PUSHR_PLAN_DETAIL_MOTION_MODEL_H

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/Environment.h"
#include "ompl_pushr/validity/Shapes.h"

// The plan checkers' model of what moves: rigid sets of boxes ("movers": cars with what they carry, blocks
// at rest) whose frames follow one car motion per step, and the exact extents those motions sweep.
namespace ompl_pushr::plan_check
{
    /** An axis-aligned bounding box; empty until something is added. */
    struct Aabb
    {
        double minX{std::numeric_limits<double>::infinity()};
        double minY{std::numeric_limits<double>::infinity()};
        double maxX{-std::numeric_limits<double>::infinity()};
        double maxY{-std::numeric_limits<double>::infinity()};

        bool empty() const { return minX > maxX; }
        void add(double x, double y);
        void add(const Aabb &other);
        void grow(double margin);
    };

    /** Boxes rigidly attached to a mover's frame (a car's rear axle, a block's centre), with what to call
        each in messages. */
    struct ShapeSet
    {
        std::vector<OrientedBox> boxes;
        std::vector<std::string> labels;
        /** The farthest any box point lies from the frame's origin. */
        double reach{0.0};

        void add(const OrientedBox &box, std::string label);
        /** Calls visit(x, y) for every box corner, in the mover's frame. */
        template <typename Visit>
        void forEachCorner(Visit &&visit) const;
    };

    /** How a mover's frame moves during one step. */
    enum class StepMotion
    {
        Still,  ///< stands at \e from
        Arc,    ///< one car motion (straight or arc) from \e from
        Blend   ///< no car motion: a straight blend of the poses, so that its sweep is still checked
    };

    /** One step of a mover: one motion of its frame from start to end, one shape set (or none: a block
        while it is carried is part of its carrier). */
    struct MotionStep
    {
        double start{0.0};
        double end{0.0};
        Pose2 from;
        Pose2 to;
        StepMotion motion{StepMotion::Still};
        ArcMotion arc;
        /** Index into the mover's shape sets, or -1 while the mover is absent. */
        int shapes{0};
        /** Movers this one may touch but not penetrate during the step (the blocks its car is about to push
            or has just delivered), -1 when unused. */
        std::array<int, 2> touchable{{-1, -1}};

        /** The frame's pose at \e time (clamped to the step). */
        Pose2 poseAt(double time) const;
        /** The largest speed of a point within \e reach of the frame's origin, m/s: v (1 + |k| reach) on an
            arc, |dxy| / T + reach |dyaw| / T on a blend, 0 standing still. */
        double pointSpeedBound(double reach) const;
        bool mayTouch(int mover) const { return mover >= 0 && (touchable[0] == mover || touchable[1] == mover); }
    };

    /** Expands \e box by the exact extent the point (localX, localY) of the moving frame sweeps during \e step
        (a circle arc about the turning centre, a segment on a straight; a conservative disc on a blend). */
    void sweepPoint(const MotionStep &step, double localX, double localY, Aabb &box);

    /** The exact bounding box of everything \e shapes sweeps during \e step. */
    Aabb sweptBox(const MotionStep &step, const ShapeSet &shapes);

    /** Something that moves or rests: a car (with what it carries) or a block. Its steps tile the checked
        time span without gaps. */
    struct Mover
    {
        enum class Kind
        {
            Robot,
            Block
        };
        Kind kind{Kind::Robot};
        /** Robot or block index. */
        int index{0};
        /** "robot 2", "block task3". */
        std::string name;
        std::vector<ShapeSet> shapeSets;
        /** The shape set that replaces a step's set when a mover may touch this one, or -1. */
        int touchShapes{-1};
        std::vector<MotionStep> steps;
        /** sweptBox() of each step (empty while absent). */
        std::vector<Aabb> stepBoxes;

        /** The index of the step that holds \e time: the last one starting at or before it. */
        std::size_t stepAt(double time) const;
        /** Fills stepBoxes. */
        void computeStepBoxes();
    };

    /** A robot whose trajectory cannot be checked: a mover that is absent over [begin, end], so that mover
        indices still match robot indices. */
    Mover absentRobot(int robot, double begin, double end);

    /** A static obstacle of the scene. */
    struct StaticObstacle
    {
        bool isCircle{false};
        OrientedBox box;
        Circle circle;
        std::string name;  ///< "box obstacle 2 at (1.000, 2.000)"
    };

    /** Everything a continuous check looks at. */
    struct Scene
    {
        std::vector<Mover> movers;
        std::vector<StaticObstacle> obstacles;
        /** Where the movers' shapes (or, with referencePointOnly, their frames' origins) must stay. */
        WorkspaceBounds arena;
        bool referencePointOnly{false};
        /** The checked time span; every mover's steps tile it. */
        double begin{0.0};
        double end{0.0};
    };

    /** The scene's static obstacles from an environment, named "box obstacle 0 at (x, y)". */
    std::vector<StaticObstacle> staticObstacles(const Environment &environment);

    /** The environment's bounds grown by its margin (FootprintInside) or as they are (ReferencePointOnly). */
    WorkspaceBounds arenaOf(const Environment &environment);

    template <typename Visit>
    void ShapeSet::forEachCorner(Visit &&visit) const
    {
        for (const OrientedBox &box : boxes)
        {
            const double c = std::cos(box.yaw);
            const double s = std::sin(box.yaw);
            for (const double along : {box.halfLength, -box.halfLength})
                for (const double across : {box.halfWidth, -box.halfWidth})
                    visit(box.centerX + c * along - s * across, box.centerY + s * along + c * across);
        }
    }
}  // namespace ompl_pushr::plan_check

#endif
