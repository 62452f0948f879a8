#ifndef OMPL_PUSHR_SIM_TRIAL_CONTROLLER_H
#define OMPL_PUSHR_SIM_TRIAL_CONTROLLER_H

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "ompl_pushr/control/TrackingMPC.h"
#include "ompl_pushr/sim/Simulator.h"
#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    /** \brief What drives one robot in a TrialRunner trial: each control period it observes the world (its
        own pose, the other robots' poses and applied speeds, the blocks) and commands its car. TrialRunner
        uses one TrackingMPC per robot by default; other controllers (the ablation study's local controller)
        run in the same loop, with the same physics, contacts and metrics. */
    class TrialController
    {
    public:
        virtual ~TrialController() = default;

        /** \brief The command for car \e robot of \e world now; \e others are the other robots' states in
            robot order without \e robot. \e scheduleTime is the shared plan clock: the simulated time, except
            that TrialRunner lets it fall behind while a robot lags (MPCParameters::holdScheduleForLaggards). */
        virtual CarControl computeControl(const Simulator &world, std::size_t robot, double scheduleTime,
                                          const std::vector<OtherRobotState> &others) = 0;

        /** \brief Whether the robot has done its job (the trial ends once every robot has and none moves). */
        virtual bool isFinished() const = 0;

        /** \brief Distance from the plan being tracked after the last call (0 without a plan). */
        virtual double offPlanDistance() const { return 0.0; }

        /** \brief How far behind its schedule the robot is after the last call, m (0 without a schedule). */
        virtual double scheduleLag() const { return 0.0; }
    };

    /** \brief Makes robot \e robot's controller for one trial (called once per robot and trial, from the
        trial's thread). */
    using TrialControllerFactory = std::function<std::unique_ptr<TrialController>(std::size_t robot)>;
}  // namespace ompl_pushr

#endif
