#ifndef OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_PATH_LENGTH_OBJECTIVE_H
#define OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_PATH_LENGTH_OBJECTIVE_H

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/ClassForward.h>

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(MultiRobotPathLengthObjective);

    /** \brief The path-length objective of a MultiRobotStateSpace (the sum of the robots' curve lengths),
        with what informed planners (BIT*, ABIT*, AIT*, Informed RRT*, SORRT*) need on a joint space:

        - informed sampling by rejection (ompl::base::RejectionInfSampler): OMPL 1.5.2's direct informed
          sampler only supports RealVector, SE(2) and SE(3) spaces and throws at setup() on a compound one;
        - an admissible cost-to-go: the sum over the robots of how far each is outside its goal's position
          tolerance. (The default, the goal's distanceGoal(), adds yaw errors in radians, which overestimate
          the path length for turning radii below a metre and would prune solutions.)

        MultiRobotSetup installs it. */
    class MultiRobotPathLengthObjective : public ompl::base::PathLengthOptimizationObjective
    {
    public:
        /** \brief For \e si, whose space must be a MultiRobotStateSpace (throws ompl::Exception otherwise). */
        explicit MultiRobotPathLengthObjective(const ompl::base::SpaceInformationPtr &si);

        /** \brief A rejection sampler of the informed set. */
        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override;
    };
}  // namespace ompl_pushr

#endif
