#include "ompl_pushr/hw_bridge/FakeFleet.h"

#include <cmath>
#include <stdexcept>

#include "ompl_pushr/sim/TrialRunner.h"

namespace ompl_pushr
{
    namespace
    {
        SimulatorParameters simulatorParameters(const PushingPhysics &physics, const FakeFleetSettings &settings)
        {
            SimulatorParameters parameters;
            parameters.controlRate = settings.physicsRate;
            parameters.substeps = settings.substeps;
            parameters.physics = physics;
            // A real car goes on after it touched another: the fake one too, so that the run ends as the bridge
            // decides (the contacts are still recorded).
            parameters.stopAtCollision = false;
            return parameters;
        }
    }  // namespace

    FakeFleet::FakeFleet(const Scenario &scenario, const std::vector<Pose2> &starts, const PushingPhysics &physics,
                         const FakeFleetSettings &settings)
        : simulator_(simulatorParameters(physics, settings), settings.seed),
          settings_(settings),
          blocks_(scenario.blocks)
    {
        if (starts.size() != scenario.robotCount())
            throw std::invalid_argument("FakeFleet: " + std::to_string(starts.size()) + " starts for " +
                                        std::to_string(scenario.robotCount()) + " robots");
        if (!(settings.commandTimeout > 0.0))
            throw std::invalid_argument("FakeFleet: the command timeout must be positive");
        const Environment environment = scenario.staticEnvironment();
        simulator_.setObstacles(environment);
        const WorkspaceBounds &b = environment.bounds;
        const double margin = environment.boundsMargin;
        simulator_.setArena({b.minX - margin, b.minY - margin, b.maxX + margin, b.maxY + margin});
        for (const Pose2 &start : starts)
            simulator_.addCar(start, settings.actuation);
        for (const Block &block : blocks_)
            simulator_.addBlock(block.start, block.size);
        commands_.assign(starts.size(), CarControl{});
        commandTimes_.assign(starts.size(), -std::numeric_limits<double>::infinity());
        applied_.assign(starts.size(), CarControl{});
    }

    void FakeFleet::start(double time)
    {
        startTime_ = time;
        started_ = true;
    }

    void FakeFleet::command(std::size_t car, const CarControl &control, double time)
    {
        if (car >= commands_.size())
            return;
        const bool finite = std::isfinite(control.speed) && std::isfinite(control.steering);
        commands_[car] = finite ? control : CarControl{};
        commandTimes_[car] = time;
    }

    void FakeFleet::advanceTo(double time)
    {
        if (!started_)
            return;
        const double period = simulator_.controlPeriod();
        while (startTime_ + simulator_.time() + period <= time + 1e-9)
        {
            const double now = startTime_ + simulator_.time();
            for (std::size_t i = 0; i < commands_.size(); ++i)
                applied_[i] = now - commandTimes_[i] <= settings_.commandTimeout + 1e-9 ? commands_[i] : CarControl{};
            simulator_.step(applied_);
        }
    }

    std::vector<double> FakeFleet::blockErrors() const
    {
        std::vector<double> errors;
        for (std::size_t j = 0; j < blocks_.size(); ++j)
            errors.push_back(distanceXY(simulator_.blockPose(j), blocks_[j].goal));
        return errors;
    }

    std::vector<Pose2> fakeFleetStarts(const Scenario &scenario, const FakeFleetSettings &settings)
    {
        std::vector<Pose2> starts;
        for (const Robot &robot : scenario.robots)
            starts.push_back(robot.start);
        if (settings.startPerturbation > 0.0)
            starts = perturbStarts(starts, settings.startPerturbation, 0.0, settings.seed);
        return starts;
    }
}  // namespace ompl_pushr
