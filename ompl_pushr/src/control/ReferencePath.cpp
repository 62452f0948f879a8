#include "ompl_pushr/control/ReferencePath.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include <ompl/util/Console.h>

#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    namespace
    {
        /** Below this a step is no motion at all (metres and radians). */
        constexpr double kNoMotion = 1e-9;

        void requireFinite(const TrajectoryPoint &point, std::size_t index)
        {
            if (!std::isfinite(point.time) || !std::isfinite(point.pose.x) || !std::isfinite(point.pose.y) ||
                !std::isfinite(point.pose.yaw))
                throw std::invalid_argument("ReferencePath: point " + std::to_string(index) + " is not finite");
        }
    }  // namespace

    ReferencePath::ReferencePath(const Trajectory &trajectory, double sampleSpacing)
    {
        if (trajectory.empty())
            throw std::invalid_argument("ReferencePath: the trajectory is empty");
        if (!(sampleSpacing > 0.0) || !std::isfinite(sampleSpacing))
            throw std::invalid_argument("ReferencePath: the sample spacing must be finite and positive");
        for (std::size_t i = 0; i < trajectory.size(); ++i)
        {
            requireFinite(trajectory[i], i);
            if (i > 0 && !(trajectory[i].time > trajectory[i - 1].time))
                throw std::invalid_argument("ReferencePath: the times of points " + std::to_string(i - 1) + " and " +
                                            std::to_string(i) + " do not increase");
        }

        auto addSample = [this](const Pose2 &pose, double arcLength, Phase phase)
        {
            const double yaw = normalizeAngle(pose.yaw);
            samples_.push_back({pose.x, pose.y, yaw, std::cos(yaw), std::sin(yaw), arcLength, 1, phase});
        };

        addSample(trajectory.front().pose, 0.0, trajectory.front().phase);
        times_.push_back(trajectory.front().time);
        arcLengths_.push_back(0.0);
        double arcLength = 0.0;
        // A stop is recorded when the robot arrives somewhere it will stand; a wait that follows at the same
        // place, or a cusp, extends the stop instead of adding one.
        auto standAt = [this](double arc, double from, double until)
        {
            if (!stops_.empty() && std::fabs(stops_.back().arcLength - arc) <= kNoMotion &&
                stops_.back().endTime >= from - 1e-9)
                stops_.back().endTime = std::max(stops_.back().endTime, until);
            else
                stops_.push_back({arc, from, until});
        };
        int runGear = 0;  // 0 until the first motion
        std::size_t runFirst = 0;
        bool warnedMovingWait = false;
        for (std::size_t i = 0; i + 1 < trajectory.size(); ++i)
        {
            const TrajectoryPoint &a = trajectory[i];
            const TrajectoryPoint &b = trajectory[i + 1];
            const double chord = distanceXY(a.pose, b.pose);
            Direction direction = a.direction;
            if (direction == Direction::Stopped && chord > kNoMotion)
            {
                if (!warnedMovingWait)
                    OMPL_WARN("ReferencePath: point %zu is flagged stopped but the robot moves; driving it forwards",
                              i);
                warnedMovingWait = true;
                direction = Direction::Forward;
            }
            const int gear = direction == Direction::Reverse ? -1 : 1;
            // The plan's own motion; a step that is none (a malformed plan) is followed as a straight blend.
            const std::optional<ArcMotion> arc =
                direction == Direction::Stopped ? std::nullopt : reconstructArc(a.pose, b.pose, gear > 0, 1e-6);
            const double motionLength = arc ? std::fabs(arc->length) : chord;
            if (direction != Direction::Stopped && motionLength > kNoMotion)
            {
                if (runGear != 0 && gear != runGear)
                {
                    runs_.push_back({runFirst, samples_.size() - 1, runGear});
                    runFirst = samples_.size() - 1;
                    standAt(arcLength, a.time, a.time);
                }
                runGear = gear;
                const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(motionLength / sampleSpacing)));
                for (std::size_t k = 1; k <= pieces; ++k)
                {
                    const double fraction = static_cast<double>(k) / static_cast<double>(pieces);
                    // The last sample is the plan's own point, so the samples pass through every point.
                    const Pose2 pose = k == pieces ? b.pose
                                       : arc       ? poseAlongArc(a.pose, *arc, fraction)
                                                   : blendPoses(a.pose, b.pose, fraction);
                    addSample(pose, arcLength + fraction * motionLength, a.phase);
                }
                arcLength += motionLength;
            }
            else
                standAt(arcLength, a.time, b.time);
            times_.push_back(b.time);
            arcLengths_.push_back(arcLength);
        }
        runs_.push_back({runFirst, samples_.size() - 1, runGear == 0 ? 1 : runGear});
        standAt(arcLength, trajectory.back().time, trajectory.back().time);
        // Backwards, so that a cusp sample keeps the gear of the run it ends.
        for (std::size_t r = runs_.size(); r-- > 0;)
            for (std::size_t i = runs_[r].first; i <= runs_[r].last; ++i)
                samples_[i].gear = runs_[r].gear;
    }

    double ReferencePath::scheduledArcLength(double time) const
    {
        if (times_.empty() || time <= times_.front())
            return 0.0;
        if (time >= times_.back())
            return arcLengths_.back();
        const std::size_t next =
            static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), time) - times_.begin());
        const double span = times_[next] - times_[next - 1];
        const double fraction = (time - times_[next - 1]) / span;
        return arcLengths_[next - 1] + fraction * (arcLengths_[next] - arcLengths_[next - 1]);
    }

    void ReferencePath::scheduledTimes(double arcLength, double &arrival, double &departure) const
    {
        const std::size_t count = arcLengths_.size();
        // First breakpoint at or beyond s: the plan arrives on the motion that ends there.
        const auto atOrBeyond = static_cast<std::size_t>(
            std::lower_bound(arcLengths_.begin(), arcLengths_.end(), arcLength) - arcLengths_.begin());
        if (atOrBeyond == 0)
            arrival = times_.front();
        else if (atOrBeyond == count)
            arrival = times_.back();
        else
        {
            const std::size_t i = atOrBeyond;
            arrival = times_[i - 1] + (arcLength - arcLengths_[i - 1]) / (arcLengths_[i] - arcLengths_[i - 1]) *
                                          (times_[i] - times_[i - 1]);
        }
        // First breakpoint strictly beyond s: the plan leaves on the motion that starts before it.
        const auto beyond = static_cast<std::size_t>(
            std::upper_bound(arcLengths_.begin(), arcLengths_.end(), arcLength) - arcLengths_.begin());
        if (beyond == count)
            departure = times_.back();
        else if (beyond == 0)
            departure = times_.front();
        else
        {
            const std::size_t i = beyond;
            departure = times_[i - 1] + (arcLength - arcLengths_[i - 1]) / (arcLengths_[i] - arcLengths_[i - 1]) *
                                            (times_[i] - times_[i - 1]);
        }
    }

    double ReferencePath::nextStop(double arcLength, double time) const
    {
        auto found = std::lower_bound(stops_.begin(), stops_.end(), arcLength,
                                      [](const Stop &stop, double s) { return stop.arcLength < s; });
        while (found != stops_.end() && found->endTime <= time)
            ++found;
        return found == stops_.end() ? length() : found->arcLength;
    }

    std::size_t ReferencePath::nearestSample(double x, double y, std::size_t first, std::size_t last) const
    {
        std::size_t best = first;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (std::size_t i = first; i <= last; ++i)
        {
            const double dx = samples_[i].x - x;
            const double dy = samples_[i].y - y;
            const double distance = dx * dx + dy * dy;
            if (distance < bestDistance)
            {
                bestDistance = distance;
                best = i;
            }
        }
        return best;
    }

    std::size_t ReferencePath::descendToNearest(double x, double y, std::size_t hint, std::size_t first,
                                                std::size_t last) const
    {
        auto squaredDistance = [&](std::size_t i)
        {
            const double dx = samples_[i].x - x;
            const double dy = samples_[i].y - y;
            return dx * dx + dy * dy;
        };
        std::size_t best = std::min(std::max(hint, first), last);
        double bestDistance = squaredDistance(best);
        while (best < last)
        {
            const double next = squaredDistance(best + 1);
            if (next >= bestDistance)
                break;
            ++best;
            bestDistance = next;
        }
        while (best > first)
        {
            const double previous = squaredDistance(best - 1);
            if (previous >= bestDistance)
                break;
            --best;
            bestDistance = previous;
        }
        return best;
    }

    std::size_t ReferencePath::sampleAtArcLength(double arcLength, std::size_t first, std::size_t last) const
    {
        const auto begin = samples_.begin() + static_cast<std::ptrdiff_t>(first);
        const auto end = samples_.begin() + static_cast<std::ptrdiff_t>(last) + 1;
        const auto found = std::lower_bound(begin, end, arcLength,
                                            [](const Sample &sample, double s) { return sample.arcLength < s; });
        return found == end ? last : static_cast<std::size_t>(found - samples_.begin());
    }
}  // namespace ompl_pushr
