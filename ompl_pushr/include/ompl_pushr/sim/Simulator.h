#ifndef OMPL_PUSHR_SIM_SIMULATOR_H
#define OMPL_PUSHR_SIM_SIMULATOR_H

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <ompl/util/ClassForward.h>

#include "ompl_pushr/sim/BlockContact.h"
#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/PushingPhysics.h"
#include "ompl_pushr/state_spaces/StablePushing.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/Environment.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(Simulator);

    /** \brief How a car's actuators deviate from its commands. Applied speed = speedGain * commanded +
        N(0, speedNoise); applied steering = commanded + steeringOffset + N(0, steeringNoise), both from the
        command given commandDelay control periods earlier (zero before that). */
    struct ActuationError
    {
        double speedGain{1.0};
        double steeringOffset{0.0};  ///< rad
        unsigned commandDelay{0};    ///< control periods
        double speedNoise{0.0};      ///< m/s, standard deviation, drawn once per control period
        double steeringNoise{0.0};   ///< rad, standard deviation, drawn once per control period
    };

    /** \brief Parameters of the Simulator. */
    struct SimulatorParameters
    {
        /** \brief Control periods per second: commands are held for 1 / controlRate seconds. */
        double controlRate{20.0};
        /** \brief Physics steps per control period (the car moves 4 mm per step at 0.4 m/s and 5 steps). */
        unsigned substeps{5};
        /** \brief The car (its wheelbase, and its physical body for car-car, car-wall and car-block contact) and
            the bumper-block-floor contact the blocks are pushed with: the scenario's physics, the same the
            plans are made for. */
        PushingPhysics physics;
        /** \brief Gap at which a car-block contact is considered, metres (above the car's motion per physics
            step; a contact with a gap only acts once the car has closed it). */
        double contactTolerance{0.01};
        /** \brief Whether step() does nothing once two cars have collided (the trial is over). */
        bool stopAtCollision{true};
    };

    /** \brief The first collision of a car. */
    struct SimulatorCollision
    {
        double time{std::numeric_limits<double>::quiet_NaN()};
        int carA{-1};
        /** \brief The other car, or -1 for a static obstacle. */
        int carB{-1};
    };

    /** \brief A fast, deterministic, I/O-free 2-D simulator of PuSHR: n car-like robots with the exact
        rear-axle kinematic model (integrateControl) and optional actuation error, and m square blocks moved
        by quasistatic pushing (BlockContact.h). A block is a body, not a passenger: a car moves it only
        through contact, rigidly while the car's motion lies in the stable set of the line contact, and
        otherwise it slides along the bumper or pivots off a corner and is lost. Any face of a car pushes
        (a car never passes through a block). Blocks do not interact with each other or with obstacles.

        Cars follow commands held for one control period (default 20 Hz), integrated in substeps. Two
        cars whose bodies overlap have collided; the simulation then stops (by default). A car overlapping a
        static obstacle (setObstacles) is a collision too. The simulated time advances without any waiting,
        so a trial runs thousands of times faster than real time. */
    class Simulator
    {
    public:
        /** \brief \e seed drives the actuation noise. Throws std::invalid_argument on unusable parameters. */
        explicit Simulator(SimulatorParameters parameters = {}, std::uint64_t seed = 0);

        /** \brief Adds a car at a rear-axle pose; returns its index. */
        std::size_t addCar(const Pose2 &pose, const ActuationError &error = {});

        /** \brief Adds a square block of side \e size centred at \e pose; returns its index. */
        std::size_t addBlock(const Pose2 &pose, double size = 0.1);

        /** \brief The static obstacles a car may collide with (the bounds are not walls). */
        void setObstacles(const Environment &environment);

        /** \brief Advances one control period with one command per car. */
        void step(const std::vector<CarControl> &commands);

        const SimulatorParameters &getParameters() const { return parameters_; }

        /** \brief Simulated seconds since the start. */
        double time() const { return static_cast<double>(substepCount_) * substepDuration_; }

        /** \brief Seconds per control period. */
        double controlPeriod() const { return 1.0 / parameters_.controlRate; }

        std::size_t carCount() const { return cars_.size(); }
        std::size_t blockCount() const { return blocks_.size(); }

        /** \brief Rear-axle pose of a car. */
        const Pose2 &carPose(std::size_t car) const { return cars_[car].pose; }

        /** \brief The control a car's actuators applied in the last period (after error and delay). */
        const CarControl &appliedControl(std::size_t car) const { return cars_[car].applied; }

        /** \brief The car's body box at its pose. */
        BoxFrame carBox(std::size_t car) const { return makeBoxFrame(carBody_, cars_[car].pose); }

        /** \brief Centre pose of a block. */
        const Pose2 &blockPose(std::size_t block) const { return blocks_[block].pose; }

        /** \brief Side of a block. */
        double blockSize(std::size_t block) const { return blocks_[block].size; }

        /** \brief The block's box at its pose. */
        BoxFrame blockBox(std::size_t block) const;

        /** \brief The contact mode of a block in the last physics step, and the car that caused it (-1 none). */
        PushMode blockMode(std::size_t block) const { return blocks_[block].mode; }
        int blockPusher(std::size_t block) const { return blocks_[block].pusher; }

        /** \brief Whether a collision happened, and the first one. */
        bool hasCollision() const { return collision_.carA >= 0; }
        const SimulatorCollision &collision() const { return collision_; }

        /** \brief Least distance between two cars' reference points (rear axles) so far, over every physics
            step; +inf with fewer than two cars. */
        double minCarDistance() const { return minCarDistance_; }

        /** \brief Physics steps in which a contact had no consistent mode (numerically degenerate contacts). */
        std::size_t unresolvedContacts() const { return unresolvedContacts_; }

    private:
        struct Car
        {
            Pose2 pose;
            ActuationError error;
            std::deque<CarControl> pending;
            CarControl applied;
        };

        struct BlockBody
        {
            Pose2 pose;
            double size{0.1};
            double limitSurfaceRadius{0.0};
            PushMode mode{PushMode::Free};
            int pusher{-1};
        };

        void pushBlocks(double duration);
        void checkCollisions();

        SimulatorParameters parameters_;
        Footprint carBody_;
        double substepDuration_;
        std::mt19937_64 random_;
        std::vector<Car> cars_;
        std::vector<BlockBody> blocks_;
        std::vector<BoxFrame> obstacleBoxes_;
        std::vector<Circle> obstacleCircles_;
        std::uint64_t substepCount_{0};
        SimulatorCollision collision_;
        double minCarDistance_{std::numeric_limits<double>::infinity()};
        std::size_t unresolvedContacts_{0};
    };
}  // namespace ompl_pushr

#endif
