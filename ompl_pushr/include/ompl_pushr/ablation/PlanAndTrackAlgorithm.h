#ifndef OMPL_PUSHR_ABLATION_PLAN_AND_TRACK_ALGORITHM_H
#define OMPL_PUSHR_ABLATION_PLAN_AND_TRACK_ALGORITHM_H

#include <string>

#include "ompl_pushr/ablation/AblationAlgorithm.h"

namespace ompl_pushr
{
    /** \brief A global plan tracked by one TrackingMPC per robot: PushrPlanner's CL-CBS plan for an
        assignment, then the trials of TrialRunner. With the optimal assignment and the MPC's inter-robot
        avoidance this is PuSHR; with manual TA GP-CA; with manual TA and avoidance off
        (MPCParameters::disableInterRobotAvoidance()) GP. */
    class PlanAndTrackAlgorithm : public AblationAlgorithm
    {
    public:
        PlanAndTrackAlgorithm(std::string name, std::string label, AssignmentRule assignment, bool interRobotAvoidance);

        std::string name() const override { return name_; }
        std::string label() const override { return label_; }
        std::string description() const override;
        PreparedAlgorithm prepare(const Scenario &scenario, const AlgorithmContext &context) const override;

        AssignmentRule assignment() const { return assignment_; }
        bool interRobotAvoidance() const { return interRobotAvoidance_; }

        /** \brief The MPC parameters its trials use: the context's, with avoidance off unless wanted. */
        MPCParameters mpcParameters(const AlgorithmContext &context) const;

    private:
        std::string name_;
        std::string label_;
        AssignmentRule assignment_;
        bool interRobotAvoidance_;
    };
}  // namespace ompl_pushr

#endif
