#include "ompl_pushr/multirobot/MultiRobotMotionValidator.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

namespace ob = ompl::base;

namespace ompl_pushr
{
    namespace
    {
        /** Every robot's steering curve of one joint motion, computed once. */
        struct JointCurve
        {
            std::vector<std::vector<CurveSegment>> segments;
            std::vector<double> lengths;
            double longest{0.0};
        };

        JointCurve jointCurve(const MultiRobotStateSpace &space, const ob::State *s1, const ob::State *s2)
        {
            JointCurve curve;
            const auto *from = s1->as<ob::CompoundState>();
            const auto *to = s2->as<ob::CompoundState>();
            for (std::size_t i = 0; i < space.getRobotCount(); ++i)
            {
                curve.segments.push_back(space.getRobotSpace(i).curveSegments(from->components[i], to->components[i]));
                curve.lengths.push_back(curveLength(curve.segments.back()));
                curve.longest = std::max(curve.longest, curve.lengths.back());
            }
            return curve;
        }

        void stateAt(const MultiRobotStateSpace &space, const JointCurve &curve, const ob::State *s1, double fraction,
                     ob::State *out)
        {
            const auto *from = s1->as<ob::CompoundState>();
            auto *state = out->as<ob::CompoundState>();
            for (std::size_t i = 0; i < space.getRobotCount(); ++i)
                space.getRobotSpace(i).stateAlongCurve(from->components[i], curve.segments[i],
                                                       fraction * curve.lengths[i], state->components[i]);
        }
    }  // namespace

    MultiRobotMotionValidator::MultiRobotMotionValidator(const ob::SpaceInformationPtr &si, double maxGap)
        : ob::MotionValidator(si), space_(dynamic_cast<const MultiRobotStateSpace *>(si->getStateSpace().get()))
    {
        if (space_ == nullptr)
            throw ompl::Exception("MultiRobotMotionValidator", "the state space must be a MultiRobotStateSpace");
        maxGap_ = maxGap;
        if (!(maxGap_ > 0.0))
        {
            double shortest = INFINITY;
            for (const RobotModel &robot : space_->getRobots())
                shortest = std::min(shortest, robot.footprint.length());
            maxGap_ = 0.05 * shortest;
        }
    }

    bool MultiRobotMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        std::pair<ob::State *, double> unused{nullptr, 0.0};
        return checkMotion(s1, s2, unused);
    }

    bool MultiRobotMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                                std::pair<ob::State *, double> &lastValid) const
    {
        const JointCurve curve = jointCurve(*space_, s1, s2);
        const auto samples = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(curve.longest / maxGap_)));
        ob::State *probe = si_->allocState();
        bool valid = true;
        std::size_t k = 1;
        for (; k <= samples; ++k)
        {
            // The last sample is s2 itself, not the curve's (numerically near) end.
            const ob::State *sample = s2;
            if (k < samples)
            {
                stateAt(*space_, curve, s1, static_cast<double>(k) / samples, probe);
                sample = probe;
            }
            if (!si_->isValid(sample))
            {
                valid = false;
                break;
            }
        }
        if (!valid && lastValid.first != nullptr)
        {
            const double fraction = static_cast<double>(k - 1) / samples;
            stateAt(*space_, curve, s1, fraction, lastValid.first);
            lastValid.second = fraction;
        }
        si_->freeState(probe);
        if (valid)
            ++valid_;
        else
            ++invalid_;
        return valid;
    }
}  // namespace ompl_pushr
