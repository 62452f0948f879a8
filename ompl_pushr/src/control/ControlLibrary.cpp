#include "ompl_pushr/control/ControlLibrary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ompl_pushr
{
    namespace
    {
        constexpr double kMaxMotherSetSize = 1e5;

        void check(bool ok, const std::string &message)
        {
            if (!ok)
                throw std::invalid_argument("ControlLibrary: " + message);
        }

        /** Squared-distance Hausdorff distance between two runs of \e count points. */
        double hausdorff(const Pose2 *a, const Pose2 *b, unsigned count)
        {
            auto directed = [count](const Pose2 *from, const Pose2 *to)
            {
                double worst = 0.0;
                for (unsigned i = 0; i < count; ++i)
                {
                    double nearest = std::numeric_limits<double>::infinity();
                    for (unsigned j = 0; j < count && nearest > worst; ++j)
                    {
                        const double dx = from[i].x - to[j].x;
                        const double dy = from[i].y - to[j].y;
                        nearest = std::min(nearest, dx * dx + dy * dy);
                    }
                    worst = std::max(worst, nearest);
                }
                return worst;
            };
            return std::sqrt(std::max(directed(a, b), directed(b, a)));
        }
    }  // namespace

    ControlLibrary::ControlLibrary(const Parameters &parameters) : parameters_(parameters)
    {
        const unsigned steps = parameters.horizonSteps;
        const unsigned levels = parameters.steeringLevels;
        const unsigned blocks = parameters.steeringBlocks;
        check(steps >= 1, "horizonSteps must be at least 1");
        check(std::isfinite(parameters.stepDuration) && parameters.stepDuration > 0.0,
              "stepDuration must be finite and positive");
        check(levels % 2 == 1, "steeringLevels must be odd so that straight is a level");
        check(blocks >= 1 && blocks <= steps, "steeringBlocks must lie in [1, horizonSteps]");
        check(std::isfinite(parameters.steeringLimit) && parameters.steeringLimit >= 0.0 &&
                  parameters.steeringLimit < 0.5 * M_PI,
              "steeringLimit must lie in [0, pi/2)");
        check(std::isfinite(parameters.speed) && parameters.speed > 0.0, "speed must be finite and positive");
        check(std::isfinite(parameters.wheelbase) && parameters.wheelbase > 0.0,
              "wheelbase must be finite and positive");
        const double motherSizeReal = std::pow(static_cast<double>(levels), static_cast<double>(blocks));
        check(motherSizeReal <= kMaxMotherSetSize, "steeringLevels ^ steeringBlocks must not exceed 100000");
        const auto motherSize = static_cast<std::size_t>(motherSizeReal + 0.5);
        check(parameters.size >= 2 && parameters.size <= motherSize + 1,
              "size must lie in [2, steeringLevels ^ steeringBlocks + 1]");

        // The middle level is exactly zero: limit * (2 i / (levels - 1) - 1) at i = (levels - 1) / 2.
        std::vector<double> levelValues(levels, 0.0);
        for (unsigned i = 0; i < levels && levels > 1; ++i)
            levelValues[i] = parameters.steeringLimit * (2.0 * i / (levels - 1) - 1.0);

        // Mother set: sequence m's block b uses level digit b of m in base `levels`, most significant first.
        std::vector<double> motherSteering(motherSize * steps);
        std::vector<Pose2> motherRollouts(motherSize * steps);
        for (std::size_t m = 0; m < motherSize; ++m)
        {
            std::size_t rest = m;
            std::vector<unsigned> digits(blocks);
            for (unsigned b = blocks; b-- > 0;)
            {
                digits[b] = static_cast<unsigned>(rest % levels);
                rest /= levels;
            }
            Pose2 pose;
            for (unsigned j = 0; j < steps; ++j)
            {
                // Block b covers steps [b N / B, (b + 1) N / B).
                const unsigned block = std::min(blocks - 1, (j * blocks) / steps);
                const double steering = levelValues[digits[block]];
                motherSteering[m * steps + j] = steering;
                pose =
                    integrateControl(pose, {parameters.speed, steering}, parameters.stepDuration, parameters.wheelbase);
                motherRollouts[m * steps + j] = pose;
            }
        }

        // Greedy farthest-point selection seeded with the straight sequence (every digit the middle level).
        std::size_t straight = 0;
        for (unsigned b = 0; b < blocks; ++b)
            straight = straight * levels + (levels - 1) / 2;
        std::vector<std::size_t> chosen{straight};
        std::vector<double> distanceToChosen(motherSize, std::numeric_limits<double>::infinity());
        std::vector<char> isChosen(motherSize, 0);
        isChosen[straight] = 1;
        while (chosen.size() + 1 < parameters.size)
        {
            const Pose2 *latest = &motherRollouts[chosen.back() * steps];
            std::size_t farthest = motherSize;
            double farthestDistance = -1.0;
            for (std::size_t m = 0; m < motherSize; ++m)
            {
                if (isChosen[m])
                    continue;
                distanceToChosen[m] =
                    std::min(distanceToChosen[m], hausdorff(&motherRollouts[m * steps], latest, steps));
                if (distanceToChosen[m] > farthestDistance)
                {
                    farthestDistance = distanceToChosen[m];
                    farthest = m;
                }
            }
            chosen.push_back(farthest);
            isChosen[farthest] = 1;
        }

        const std::size_t size = chosen.size() + 1;
        stop_.assign(size, 0);
        stop_[stopIndex()] = 1;
        steering_.assign(size * steps, 0.0);
        rollouts_.assign(size * steps, Pose2{});
        for (std::size_t k = 0; k < chosen.size(); ++k)
            for (unsigned j = 0; j < steps; ++j)
            {
                steering_[(k + 1) * steps + j] = motherSteering[chosen[k] * steps + j];
                rollouts_[(k + 1) * steps + j] = motherRollouts[chosen[k] * steps + j];
            }
        rolloutCos_.resize(rollouts_.size());
        rolloutSin_.resize(rollouts_.size());
        for (std::size_t i = 0; i < rollouts_.size(); ++i)
        {
            rolloutCos_[i] = std::cos(rollouts_[i].yaw);
            rolloutSin_[i] = std::sin(rollouts_[i].yaw);
        }
    }

    double ControlLibrary::hausdorffDistance(std::size_t a, std::size_t b) const
    {
        const unsigned steps = parameters_.horizonSteps;
        return hausdorff(&rollouts_[a * steps], &rollouts_[b * steps], steps);
    }
}  // namespace ompl_pushr
