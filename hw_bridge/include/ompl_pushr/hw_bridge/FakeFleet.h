#ifndef OMPL_PUSHR_HW_BRIDGE_FAKE_FLEET_H
#define OMPL_PUSHR_HW_BRIDGE_FAKE_FLEET_H

#include <cstddef>
#include <limits>
#include <vector>

#include <ompl/util/ClassForward.h>

#include "ompl_pushr/hw_bridge/BridgeConfig.h"
#include "ompl_pushr/scenario/Scenario.h"
#include "ompl_pushr/sim/Simulator.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(FakeFleet);

    /** \brief The ROS-free heart of pushr_fake_car: MuSHR cars and their blocks in the project's Simulator (its
        car model and quasistatic pushing, the scenario's physics, arena and obstacles), driven by commands
        that arrive at any time and are dropped after the mux's timeout, and advanced to a given ROS time in
        whole simulator periods. */
    class FakeFleet
    {
    public:
        /** \brief The scenario's cars at \e starts (one per robot) and its blocks, with \e physics (the plan's;
            the scenario's if they are the same). Throws std::invalid_argument on unusable settings. */
        FakeFleet(const Scenario &scenario, const std::vector<Pose2> &starts, const PushingPhysics &physics,
                  const FakeFleetSettings &settings);

        /** \brief The simulation starts at ROS time \e time (the first advanceTo() counts from here). */
        void start(double time);

        /** \brief Whether start() was called. */
        bool started() const { return started_; }

        /** \brief A command for car \e car received at ROS time \e time; a non-finite one counts as zero. */
        void command(std::size_t car, const CarControl &control, double time);

        /** \brief Steps the simulator through every whole period that ends by ROS time \e time, each with the
            commands then in force (zero for a car whose last command is older than the timeout). */
        void advanceTo(double time);

        /** \brief The ROS time the simulation has reached. */
        double time() const { return startTime_ + simulator_.time(); }

        const Simulator &simulator() const { return simulator_; }
        const std::vector<Block> &blocks() const { return blocks_; }

        /** \brief Distance of each block's centre from its goal, metres. */
        std::vector<double> blockErrors() const;

    private:
        Simulator simulator_;
        FakeFleetSettings settings_;
        std::vector<Block> blocks_;
        std::vector<CarControl> commands_;
        std::vector<double> commandTimes_;
        std::vector<CarControl> applied_;
        bool started_{false};
        double startTime_{0.0};
    };

    /** \brief The fake cars' starts: the scenario's, each moved uniformly within settings.startPerturbation
        metres (seeded by settings.seed). */
    std::vector<Pose2> fakeFleetStarts(const Scenario &scenario, const FakeFleetSettings &settings);
}  // namespace ompl_pushr

#endif
