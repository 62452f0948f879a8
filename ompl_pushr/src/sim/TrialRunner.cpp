#include "ompl_pushr/sim/TrialRunner.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include <ompl/util/Console.h>

#include "ompl_pushr/control/TrackingMPC.h"
#include "ompl_pushr/state_spaces/StablePushing.h"

namespace ompl_pushr
{
    namespace
    {
        void require(bool ok, const std::string &message)
        {
            if (!ok)
                throw std::invalid_argument("TrialRunner: " + message);
        }
    }  // namespace

    namespace
    {
        /** The default controller: PuSHR's MPC tracking the robot's plan. */
        class TrackingController : public TrialController
        {
        public:
            TrackingController(const MPCParameters &parameters, const Environment &environment,
                               ControlLibraryPtr freeLibrary, ControlLibraryPtr pushLibrary, const Trajectory &plan)
                : mpc_(parameters, environment, std::move(freeLibrary), std::move(pushLibrary))
            {
                mpc_.setPlan(plan);
            }

            CarControl computeControl(const Simulator &world, std::size_t robot, double scheduleTime,
                                      const std::vector<OtherRobotState> &others) override
            {
                return mpc_.computeControl(world.carPose(robot), scheduleTime, others);
            }

            double scheduleLag() const override
            {
                const TrackingStatus &status = mpc_.getStatus();
                return status.state == TrackingState::Tracking ? status.scheduleLag : 0.0;
            }

            bool isFinished() const override { return mpc_.isFinished(); }

            double offPlanDistance() const override
            {
                const TrackingStatus &status = mpc_.getStatus();
                return status.state == TrackingState::Tracking ? status.offPlanDistance : 0.0;
            }

        private:
            TrackingMPC mpc_;
        };
    }  // namespace

    TrialRunner::TrialRunner(std::vector<Trajectory> plans, std::vector<Block> blocks, Environment environment,
                             TrialOptions options)
        : plans_(std::move(plans)),
          blocks_(std::move(blocks)),
          environment_(std::move(environment)),
          options_(std::move(options))
    {
        require(!plans_.empty(), "there are no plans");
        for (std::size_t i = 0; i < plans_.size(); ++i)
            require(!plans_[i].empty(), "the plan of robot " + std::to_string(i) + " is empty");
        for (const Trajectory &plan : plans_)
            starts_.push_back(plan.front().pose);
        setUp();
        // Fails early on malformed plans rather than inside a trial.
        TrackingMPC probe(options_.mpc, environment_, freeLibrary_, pushLibrary_);
        for (const Trajectory &plan : plans_)
            probe.setPlan(plan);
    }

    TrialRunner::TrialRunner(std::vector<Pose2> starts, TrialControllerFactory controllers, std::vector<Block> blocks,
                             Environment environment, TrialOptions options)
        : starts_(std::move(starts)),
          controllerFactory_(std::move(controllers)),
          blocks_(std::move(blocks)),
          environment_(std::move(environment)),
          options_(std::move(options))
    {
        require(!starts_.empty(), "there are no robots");
        require(static_cast<bool>(controllerFactory_), "the controller factory is empty");
        require(options_.timeLimit > 0.0, "a trial without plans needs a positive timeLimit");
        setUp();
    }

    void TrialRunner::setUp()
    {
        require(options_.actuation.size() <= 1 || options_.actuation.size() == starts_.size(),
                "give one actuation error per robot, one for all, or none");
        require(std::isfinite(options_.goalTolerance) && options_.goalTolerance > 0.0,
                "goalTolerance must be finite and positive");
        require(std::isfinite(options_.timeLimit) && options_.timeLimit >= 0.0,
                "timeLimit must be finite and non-negative");
        require(std::isfinite(options_.timeSlack) && options_.timeSlack >= 0.0,
                "timeSlack must be finite and non-negative");
        options_.simulator.physics = options_.physics;
        options_.mpc.physics = options_.physics;
        // The carrying footprint and the push steering cap must hold for the largest block.
        if (!blocks_.empty())
            options_.mpc.blockSize = std::max_element(blocks_.begin(), blocks_.end(),
                                                      [](const Block &a, const Block &b) { return a.size < b.size; })
                                         ->size;
        warnIfPushesCannotHold();
        if (!controllerFactory_)
        {
            freeLibrary_ = TrackingMPC::makeLibrary(options_.mpc, false);
            pushLibrary_ = TrackingMPC::makeLibrary(options_.mpc, true);
        }
    }

    std::vector<std::unique_ptr<TrialController>> TrialRunner::makeControllers() const
    {
        std::vector<std::unique_ptr<TrialController>> controllers;
        for (std::size_t i = 0; i < starts_.size(); ++i)
        {
            controllers.push_back(controllerFactory_
                                      ? controllerFactory_(i)
                                      : std::make_unique<TrackingController>(options_.mpc, environment_, freeLibrary_,
                                                                             pushLibrary_, plans_[i]));
            require(controllers.back() != nullptr,
                    "the controller factory made no controller for robot " + std::to_string(i));
        }
        return controllers;
    }

    void TrialRunner::warnIfPushesCannotHold() const
    {
        double offset = 0.0;
        for (const ActuationError &error : options_.actuation)
            offset = std::max(offset, std::fabs(error.steeringOffset));
        for (const Block &block : blocks_)
        {
            const double limit = options_.physics.stableSteeringLimit(block.size);
            const double applied = std::min(options_.mpc.pushSteeringLimit, limit) + offset;
            if (applied > limit)
            {
                OMPL_WARN(
                    "TrialRunner: a steering offset of %.3f rad lets the pushing cars steer %.3f rad, beyond "
                    "the %.3f rad that keeps a %.2f m block on the bumper: blocks may be lost",
                    offset, applied, limit, block.size);
                return;
            }
        }
    }

    std::vector<Pose2> TrialRunner::planStarts() const
    {
        return starts_;
    }

    double TrialRunner::planEndTime() const
    {
        double end = 0.0;
        for (const Trajectory &plan : plans_)
            end = std::max(end, plan.back().time);
        return end;
    }

    TrialMetrics TrialRunner::run(std::uint64_t seed) const
    {
        return run(planStarts(), seed);
    }

    bool TrialRunner::holdsSchedule(const std::vector<std::unique_ptr<TrialController>> &controllers) const
    {
        const MPCParameters &mpc = options_.mpc;
        if (!mpc.holdScheduleForLaggards)
            return false;
        for (const auto &controller : controllers)
            if (controller->scheduleLag() > mpc.scheduleHoldLag * mpc.speed)
                return true;
        return false;
    }

    TrialMetrics TrialRunner::run(const std::vector<Pose2> &starts, std::uint64_t seed) const
    {
        require(starts.size() == starts_.size(), "give one start per robot");
        const std::size_t robots = starts_.size();

        Simulator simulator(options_.simulator, seed);
        simulator.setObstacles(environment_);
        if (environment_.boundsPolicy == BoundsPolicy::FootprintInside)
        {
            const double margin = environment_.boundsMargin;
            const WorkspaceBounds &b = environment_.bounds;
            simulator.setArena({b.minX - margin, b.minY - margin, b.maxX + margin, b.maxY + margin});
        }
        std::vector<std::unique_ptr<TrialController>> controllers = makeControllers();
        for (std::size_t i = 0; i < robots; ++i)
        {
            const ActuationError error = options_.actuation.empty()       ? ActuationError{}
                                         : options_.actuation.size() == 1 ? options_.actuation.front()
                                                                          : options_.actuation[i];
            simulator.addCar(starts[i], error);
        }
        for (const Block &block : blocks_)
            simulator.addBlock(block.start, block.size);

        TrialMetrics metrics;
        metrics.maxOffPlanDistance.assign(robots, 0.0);
        metrics.blockArrivalTimes.assign(blocks_.size(), std::numeric_limits<double>::quiet_NaN());
        auto recordTrace = [&]()
        {
            if (!options_.recordTrace)
                return;
            metrics.trace.times.push_back(simulator.time());
            std::vector<Pose2> cars, blocks;
            for (std::size_t i = 0; i < robots; ++i)
                cars.push_back(simulator.carPose(i));
            for (std::size_t j = 0; j < blocks_.size(); ++j)
                blocks.push_back(simulator.blockPose(j));
            metrics.trace.carPoses.push_back(std::move(cars));
            metrics.trace.blockPoses.push_back(std::move(blocks));
        };
        // A block arrives at the end of the control period in which it entered its goal region to stay.
        auto updateArrivals = [&]()
        {
            for (std::size_t j = 0; j < blocks_.size(); ++j)
            {
                const bool inGoal = distanceXY(simulator.blockPose(j), blocks_[j].goal) <= options_.goalTolerance;
                if (!inGoal)
                    metrics.blockArrivalTimes[j] = std::numeric_limits<double>::quiet_NaN();
                else if (std::isnan(metrics.blockArrivalTimes[j]))
                    metrics.blockArrivalTimes[j] = simulator.time();
            }
        };
        recordTrace();
        updateArrivals();

        // Without a fixed limit the trial ends timeSlack after the plans' end on the schedule clock, which holds
        // for laggards slow down (to scheduleHoldRate at most, so the trial still ends).
        const bool onSchedule = options_.timeLimit <= 0.0;
        const double timeLimit = onSchedule ? planEndTime() + options_.timeSlack : options_.timeLimit;
        std::vector<std::vector<OtherRobotState>> others(robots, std::vector<OtherRobotState>(robots - 1));
        std::vector<CarControl> commands(robots);
        bool allFinished = false;
        // The shared plan clock: it follows the simulated time, but slows while a robot is far behind.
        double scheduleTime = 0.0;
        while ((onSchedule ? scheduleTime : simulator.time()) < timeLimit - 1e-9)
        {
            for (std::size_t i = 0; i < robots; ++i)
            {
                std::size_t k = 0;
                for (std::size_t o = 0; o < robots; ++o)
                    if (o != i)
                        others[i][k++] = {simulator.carPose(o), simulator.appliedControl(o).speed};
            }
            allFinished = true;
            for (std::size_t i = 0; i < robots; ++i)
            {
                commands[i] = controllers[i]->computeControl(simulator, i, scheduleTime, others[i]);
                metrics.maxOffPlanDistance[i] =
                    std::max(metrics.maxOffPlanDistance[i], controllers[i]->offPlanDistance());
                allFinished = allFinished && controllers[i]->isFinished();
            }
            // Done once every robot has finished and no delayed command still moves a car.
            bool stillMoving = false;
            for (std::size_t i = 0; i < robots; ++i)
                stillMoving = stillMoving || simulator.appliedControl(i).speed != 0.0;
            if (allFinished && !stillMoving)
                break;
            const bool hold = holdsSchedule(controllers);
            const double before = simulator.time();
            simulator.step(commands);
            const double elapsed = simulator.time() - before;
            scheduleTime += hold ? options_.mpc.scheduleHoldRate * elapsed : elapsed;
            if (hold)
                metrics.scheduleHeld += elapsed;
            recordTrace();
            updateArrivals();
            if (simulator.hasCollision())
                break;
        }

        metrics.collision = simulator.hasCollision();
        metrics.firstCollision = simulator.collision();
        metrics.contacts = simulator.contactEvents();
        if (const ContactEvent *failing = simulator.firstFailingContact())
            metrics.failingContact = *failing;
        metrics.timeout = !metrics.collision && !allFinished;
        metrics.duration = simulator.time();
        metrics.minDistance = simulator.minCarDistance();
        metrics.unresolvedContacts = simulator.unresolvedContacts();
        bool allArrived = true;
        double lastArrival = 0.0;
        for (std::size_t j = 0; j < blocks_.size(); ++j)
        {
            metrics.blockErrors.push_back(distanceXY(simulator.blockPose(j), blocks_[j].goal));
            allArrived = allArrived && !std::isnan(metrics.blockArrivalTimes[j]);
            if (!std::isnan(metrics.blockArrivalTimes[j]))
                lastArrival = std::max(lastArrival, metrics.blockArrivalTimes[j]);
        }
        metrics.makespan = allArrived ? lastArrival : std::numeric_limits<double>::quiet_NaN();
        metrics.success = allArrived && !metrics.collision;
        for (std::size_t i = 0; i < robots; ++i)
            metrics.finalCarPoses.push_back(simulator.carPose(i));
        for (std::size_t j = 0; j < blocks_.size(); ++j)
            metrics.finalBlockPoses.push_back(simulator.blockPose(j));
        return metrics;
    }

    std::vector<Pose2> perturbStarts(const std::vector<Pose2> &starts, double radius, double yawRange,
                                     std::uint64_t seed)
    {
        if (!(radius >= 0.0) || !(yawRange >= 0.0) || !std::isfinite(radius) || !std::isfinite(yawRange))
            throw std::invalid_argument("perturbStarts: radius and yawRange must be finite and non-negative");
        std::mt19937_64 random(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<Pose2> perturbed;
        for (const Pose2 &start : starts)
        {
            // sqrt of a uniform draw spreads the points uniformly over the disc's area.
            const double distance = radius * std::sqrt(unit(random));
            const double direction = 2.0 * M_PI * unit(random);
            const double turn = yawRange * (2.0 * unit(random) - 1.0);
            perturbed.push_back({start.x + distance * std::cos(direction), start.y + distance * std::sin(direction),
                                 normalizeAngle(start.yaw + turn)});
        }
        return perturbed;
    }
}  // namespace ompl_pushr
