#ifndef OMPL_PUSHR_TESTS_CONTROL_TEST_PLANS_H
#define OMPL_PUSHR_TESTS_CONTROL_TEST_PLANS_H

#include <cmath>
#include <vector>

#include "ompl_pushr/plan/Trajectory.h"
#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    namespace test
    {
        /** One CL-CBS-like step: a wait, or a straight / arc of speed * stepDuration in a gear. */
        struct Step
        {
            Direction direction{Direction::Forward};
            double steering{0.0};  ///< rad, positive = left
            Phase phase{Phase::Approach};
        };

        inline Step forward(double steering = 0.0, Phase phase = Phase::Approach)
        {
            return {Direction::Forward, steering, phase};
        }

        inline Step reverse(double steering = 0.0, Phase phase = Phase::BackOff)
        {
            return {Direction::Reverse, steering, phase};
        }

        inline Step wait()
        {
            return {Direction::Stopped, 0.0, Phase::Wait};
        }

        inline std::vector<Step> repeat(const Step &step, unsigned count)
        {
            return std::vector<Step>(count, step);
        }

        inline std::vector<Step> operator+(std::vector<Step> a, const std::vector<Step> &b)
        {
            a.insert(a.end(), b.begin(), b.end());
            return a;
        }

        /** A timed plan as CL-CBS emits it: one point per step of \e stepDuration seconds, the final point
            Stopped. */
        inline Trajectory makePlan(const Pose2 &start, const std::vector<Step> &steps, double stepDuration = 0.5,
                                   double speed = kPaperSpeedLimit, double startTime = 0.0)
        {
            Trajectory plan;
            Pose2 pose = start;
            double time = startTime;
            for (const Step &step : steps)
            {
                plan.push_back({time, pose, step.direction, step.phase});
                if (step.direction != Direction::Stopped)
                {
                    const double signedSpeed = step.direction == Direction::Reverse ? -speed : speed;
                    pose = integrateControl(pose, {signedSpeed, step.steering}, stepDuration, kMushrWheelbase);
                }
                time += stepDuration;
            }
            plan.push_back({time, pose, Direction::Stopped, steps.empty() ? Phase::Wait : steps.back().phase});
            return plan;
        }

        /** Distance from a point to the plan's polyline (dense enough for plans of 0.2 m steps when the
            plan is resampled first). */
        inline double distanceToPolyline(const std::vector<Pose2> &points, double x, double y)
        {
            double best = INFINITY;
            for (std::size_t i = 0; i + 1 < points.size(); ++i)
            {
                const double ax = points[i].x, ay = points[i].y;
                const double bx = points[i + 1].x, by = points[i + 1].y;
                const double ux = bx - ax, uy = by - ay;
                const double length2 = ux * ux + uy * uy;
                double t = length2 > 0.0 ? ((x - ax) * ux + (y - ay) * uy) / length2 : 0.0;
                t = std::max(0.0, std::min(1.0, t));
                best = std::min(best, std::hypot(x - (ax + t * ux), y - (ay + t * uy)));
            }
            if (points.size() == 1)
                best = std::hypot(x - points[0].x, y - points[0].y);
            return best;
        }
    }  // namespace test
}  // namespace ompl_pushr

#endif
