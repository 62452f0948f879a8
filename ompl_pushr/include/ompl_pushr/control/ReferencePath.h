#ifndef OMPL_PUSHR_CONTROL_REFERENCE_PATH_H
#define OMPL_PUSHR_CONTROL_REFERENCE_PATH_H

#include <cstddef>
#include <vector>

#include "ompl_pushr/plan/Trajectory.h"
#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr
{
    /** \brief A robot's plan as the MPC tracks it: the path resampled densely along the car motions that
        join the plan's points (straights and arcs rebuilt from consecutive poses), split into gear runs
        at the cusps, plus the schedule s(t) of arc length over time.

        Arc length grows along the path whatever the gear, so "progress" is one monotone number. Waits add
        no samples; they are flat stretches of the schedule. A run is a maximal stretch driven in one gear;
        consecutive runs share their cusp sample. */
    class ReferencePath
    {
    public:
        /** \brief One point of the resampled path. */
        struct Sample
        {
            double x{0.0};
            double y{0.0};
            double yaw{0.0};
            double cosYaw{1.0};
            double sinYaw{0.0};
            double arcLength{0.0};  ///< metres from the start, along the path
            int gear{1};            ///< +1 forward, -1 reverse: the gear of the run it belongs to
            Phase phase{Phase::Wait};
        };

        /** \brief A stretch of the path driven in one gear: samples [first, last]. */
        struct Run
        {
            std::size_t first{0};
            std::size_t last{0};
            int gear{1};
        };

        /** \brief Where the plan stands still: a wait, a cusp or the final point. */
        struct Stop
        {
            double arcLength{0.0};
            double startTime{0.0};  ///< s, when the plan arrives there
            double endTime{0.0};    ///< s, when it leaves (the plan's end time for the final point)
        };

        /** \brief An empty path (nothing to track). */
        ReferencePath() = default;

        /** \brief Resamples \e trajectory with samples at most \e sampleSpacing metres apart. Throws
            std::invalid_argument if the trajectory is empty, has non-finite values or times that do not
            increase. A point flagged Stopped whose successor lies elsewhere is driven forwards. */
        ReferencePath(const Trajectory &trajectory, double sampleSpacing);

        bool empty() const { return samples_.empty(); }
        const std::vector<Sample> &samples() const { return samples_; }
        const Sample &sample(std::size_t index) const { return samples_[index]; }
        const std::vector<Run> &runs() const { return runs_; }

        /** \brief The stops in increasing arc length (and time); consecutive waits at one place are one stop. */
        const std::vector<Stop> &stops() const { return stops_; }

        /** \brief Arc length of the first stop at or beyond \e arcLength that the plan has not left by \e time
            (the end of the path if none). */
        double nextStop(double arcLength, double time) const;

        /** \brief Total arc length, metres. */
        double length() const { return samples_.empty() ? 0.0 : samples_.back().arcLength; }

        /** \brief Time of the plan's last point, s. */
        double endTime() const { return times_.empty() ? 0.0 : times_.back(); }

        /** \brief Pose of a sample. */
        Pose2 pose(std::size_t index) const
        {
            const Sample &s = samples_[index];
            return {s.x, s.y, s.yaw};
        }

        /** \brief Arc length the plan has covered at \e time: linear along each motion, flat during waits,
            clamped to [0, length()] outside the plan's time span. */
        double scheduledArcLength(double time) const;

        /** \brief When the plan is at arc length \e arcLength: from \e arrival to \e departure (equal while it
            moves through, a span where it waits; the plan's first time before the start, its last time at or
            beyond the end). The inverse of scheduledArcLength(). */
        void scheduledTimes(double arcLength, double &arrival, double &departure) const;

        /** \brief Index of the sample nearest to (x, y) among [first, last] (the first one on ties). */
        std::size_t nearestSample(double x, double y, std::size_t first, std::size_t last) const;

        /** \brief A sample in [first, last] nearest to (x, y), found by walking from \e hint while the distance
            drops: the nearest one when the point lies closer to the path than the path's radius of curvature
            (the MPC's rollouts do), at a few distance evaluations instead of a scan. */
        std::size_t descendToNearest(double x, double y, std::size_t hint, std::size_t first, std::size_t last) const;

        /** \brief The first sample in [first, last] whose arc length reaches \e arcLength, else \e last. */
        std::size_t sampleAtArcLength(double arcLength, std::size_t first, std::size_t last) const;

    private:
        std::vector<Sample> samples_;
        std::vector<Run> runs_;
        std::vector<Stop> stops_;
        /** \brief The plan's point times and the arc length at each: the schedule's breakpoints. */
        std::vector<double> times_;
        std::vector<double> arcLengths_;
    };
}  // namespace ompl_pushr

#endif
