#ifndef OMPL_PUSHR_CONTROL_CONTROL_LIBRARY_H
#define OMPL_PUSHR_CONTROL_CONTROL_LIBRARY_H

#include <cstddef>
#include <vector>

#include <ompl/util/ClassForward.h>

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(ControlLibrary);

    /** \brief The fixed set of steering sequences the sampling MPC chooses from (docs/original-pushr.md §5.2).

        The mother set holds every sequence of \e steeringBlocks constant-steering blocks, each block one
        of \e steeringLevels values spread evenly over [-steeringLimit, steeringLimit] and held for an equal
        share of the \e horizonSteps steps. Each is rolled out from the origin at \e speed with the exact
        arc model (integrateControl). Starting from the straight sequence, greedy farthest-point selection
        then adds the sequence whose rollout is farthest, in symmetric Hausdorff distance over the xy
        points, from all chosen ones, until \e size - 1 are chosen; ties go to the lowest mother-set index,
        so the library is deterministic. Finally the stop sequence (speed 0) is added: sequence 0 is
        stop, sequence 1 straight.

        The original overwrote an arbitrary slot of its pruned set with the stop (Python dict order); here
        the stop is an extra member and the straight sequence always stays.

        The rollouts from the origin are kept, so an MPC places them at the car's pose with one rigid
        transform instead of integrating them again. A reverse rollout of the same steering is the
        forward one mirrored (x, yaw) -> (-x, -yaw). Immutable after construction; share one library
        between MPCs (ControlLibraryPtr). */
    class ControlLibrary
    {
    public:
        /** \brief What the library is built from. */
        struct Parameters
        {
            /** \brief Sequences in the library, the stop sequence included. */
            unsigned size{30};
            unsigned horizonSteps{12};
            double stepDuration{0.125};  ///< s
            unsigned steeringLevels{9};  ///< odd
            unsigned steeringBlocks{3};
            double steeringLimit{0.38};  ///< rad
            double speed{kPaperSpeedLimit};
            double wheelbase{kMushrWheelbase};
        };

        /** \brief Builds the library; throws std::invalid_argument on unusable parameters. */
        explicit ControlLibrary(const Parameters &parameters);

        /** \brief The parameters it was built from. */
        const Parameters &getParameters() const { return parameters_; }

        /** \brief Number of sequences. */
        std::size_t size() const { return stop_.size(); }

        /** \brief Steps per sequence. */
        unsigned horizonSteps() const { return parameters_.horizonSteps; }

        /** \brief Index of the stop sequence. */
        static constexpr std::size_t stopIndex() { return 0; }

        /** \brief Index of the straight sequence. */
        static constexpr std::size_t straightIndex() { return 1; }

        /** \brief Whether sequence \e sequence stands still (speed 0). */
        bool isStop(std::size_t sequence) const { return stop_[sequence]; }

        /** \brief Steering of \e sequence at \e step (0-based), rad. */
        double steering(std::size_t sequence, unsigned step) const
        {
            return steering_[sequence * parameters_.horizonSteps + step];
        }

        /** \brief The control of \e sequence at \e step driven forwards (speed = +speed, or 0 for stop). */
        CarControl control(std::size_t sequence, unsigned step) const
        {
            return {isStop(sequence) ? 0.0 : parameters_.speed, steering(sequence, step)};
        }

        /** \brief Pose after \e step + 1 steps of \e sequence, driven forwards from the origin. */
        const Pose2 &rolloutPose(std::size_t sequence, unsigned step) const
        {
            return rollouts_[sequence * parameters_.horizonSteps + step];
        }

        /** \brief cos and sin of rolloutPose(sequence, step).yaw, precomputed for the MPC's transforms. */
        double rolloutCos(std::size_t sequence, unsigned step) const
        {
            return rolloutCos_[sequence * parameters_.horizonSteps + step];
        }
        double rolloutSin(std::size_t sequence, unsigned step) const
        {
            return rolloutSin_[sequence * parameters_.horizonSteps + step];
        }

        /** \brief Symmetric Hausdorff distance between the xy points of two rollouts (the dispersion metric). */
        double hausdorffDistance(std::size_t a, std::size_t b) const;

    private:
        Parameters parameters_;
        std::vector<char> stop_;
        std::vector<double> steering_;
        std::vector<Pose2> rollouts_;
        std::vector<double> rolloutCos_;
        std::vector<double> rolloutSin_;
    };
}  // namespace ompl_pushr

#endif
