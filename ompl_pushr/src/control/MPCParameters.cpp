#include "ompl_pushr/control/MPCParameters.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ompl_pushr
{
    namespace
    {
        /** The mother set has steeringLevels^steeringBlocks members; beyond this its dispersion selection
            (quadratic in it) stops being a one-off cost. */
        constexpr double kMaxMotherSetSize = 1e5;

        std::string formatValue(double value)
        {
            std::ostringstream out;
            out.precision(6);
            out << value;
            return out.str();
        }

        /** Collects the first problem; later checks are skipped once one is found. */
        class ProblemFinder
        {
        public:
            void require(bool ok, const char *key, const char *problem, double value)
            {
                if (!ok && !problem_)
                    problem_ = MPCParameterProblem{key, problem, formatValue(value)};
            }

            void positive(double value, const char *key)
            {
                require(std::isfinite(value) && value > 0.0, key, "must be finite and positive", value);
            }

            void nonNegative(double value, const char *key)
            {
                require(std::isfinite(value) && value >= 0.0, key, "must be finite and non-negative", value);
            }

            void steering(double value, const char *key)
            {
                require(std::isfinite(value) && value > 0.0 && value < 0.5 * M_PI, key, "must lie in (0, pi/2) rad",
                        value);
            }

            const std::optional<MPCParameterProblem> &problem() const { return problem_; }

        private:
            std::optional<MPCParameterProblem> problem_;
        };
    }  // namespace

    const char *toString(CrossTrackModel model)
    {
        switch (model)
        {
            case CrossTrackModel::Path:
                return "path";
            case CrossTrackModel::ReferenceLine:
                return "reference_line";
        }
        return "unknown";
    }

    std::optional<MPCParameterProblem> MPCParameters::findProblem() const
    {
        ProblemFinder check;
        check.positive(physics.car.wheelbase, "physics.car.wheelbase");
        check.positive(blockSize, "block_size");
        check.positive(speed, "speed");

        check.require(rolloutCount >= 2, "rollout_count", "must be at least 2 (the stop and the straight sequence)",
                      rolloutCount);
        check.require(horizonSteps >= 1 && horizonSteps <= 1000, "horizon_steps", "must lie in [1, 1000]",
                      horizonSteps);
        check.positive(stepDuration, "step_duration");
        check.require(steeringLevels % 2 == 1, "steering_levels", "must be odd so that straight is a level",
                      steeringLevels);
        check.require(steeringBlocks >= 1 && steeringBlocks <= horizonSteps, "steering_blocks",
                      "must lie in [1, horizon_steps]", steeringBlocks);
        const double motherSetSize = std::pow(static_cast<double>(steeringLevels), static_cast<double>(steeringBlocks));
        check.require(motherSetSize <= kMaxMotherSetSize, "steering_blocks",
                      "steering_levels ^ steering_blocks must not exceed 100000", motherSetSize);
        check.require(rolloutCount <= motherSetSize + 1.0, "rollout_count",
                      "must not exceed steering_levels ^ steering_blocks + 1 (the mother set and the stop)",
                      rolloutCount);
        check.steering(freeSteeringLimit, "free_steering_limit");
        check.steering(pushSteeringLimit, "push_steering_limit");

        check.positive(lookAheadDistance, "look_ahead_distance");
        check.positive(progressWindow, "progress_window");
        check.nonNegative(pushSteeringLead, "push_steering_lead");
        check.require(std::isfinite(sampleSpacing) && sampleSpacing > 0.0 && sampleSpacing <= 0.5, "sample_spacing",
                      "must lie in (0, 0.5] m", sampleSpacing);

        check.nonNegative(crossTrackWeight, "cross_track_weight");
        check.nonNegative(timingWeight, "timing_weight");
        check.nonNegative(collisionWeight, "collision_weight");
        check.positive(collisionScale, "collision_scale");
        check.nonNegative(collisionCutoff, "collision_cutoff");
        check.require(std::isfinite(timingOffset), "timing_offset", "must be finite", timingOffset);

        check.positive(goalTolerance, "goal_tolerance");
        check.positive(gearSwitchTolerance, "gear_switch_tolerance");
        check.nonNegative(blockedCuspTolerance, "blocked_cusp_tolerance");
        check.nonNegative(yieldClearance, "yield_clearance");
        check.nonNegative(obstacleClearance, "obstacle_clearance");
        check.positive(scheduleHoldLag, "schedule_hold_lag");
        check.positive(scheduleHoldRate, "schedule_hold_rate");
        check.require(scheduleHoldRate <= 1.0, "schedule_hold_rate", "must be at most 1", scheduleHoldRate);

        check.positive(physics.contact.bumperFriction, "physics.bumper_friction");
        return check.problem();
    }

    void MPCParameters::disableInterRobotAvoidance()
    {
        collisionWeight = 0.0;
        yieldToOthers = false;
        holdScheduleForLaggards = false;
    }

    double MPCParameters::pushSteering() const
    {
        return std::min(pushSteeringLimit, physics.stableSteeringLimit(blockSize));
    }

    void MPCParameters::validate() const
    {
        if (const auto problem = findProblem())
            throw std::invalid_argument("MPCParameters: " + problem->key + ": " + problem->problem + " (got " +
                                        problem->value + ")");
    }
}  // namespace ompl_pushr
