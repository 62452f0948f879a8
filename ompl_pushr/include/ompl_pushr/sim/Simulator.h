#ifndef OMPL_PUSHR_SIM_SIMULATOR_H
#define OMPL_PUSHR_SIM_SIMULATOR_H

#include <cstddef>
#include <cstdint>
#include <array>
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

    /** \brief What touched what in a ContactEvent. */
    enum class ContactKind
    {
        CarCar,        ///< two car bodies overlap: a collision, the trial fails
        CarWall,       ///< a car body reaches the arena's wall: the trial fails
        CarObstacle,   ///< a car body reaches a static obstacle: the trial fails
        CarBlock,      ///< a car touches a block (a push begins; any face of a car pushes)
        BlockBlock,    ///< a pushed block meets another block: the trial fails
        BlockWall,     ///< a pushed block meets the arena's wall and stops (so does its pusher)
        BlockObstacle  ///< a pushed block meets a static obstacle and stops (so does its pusher)
    };

    /** \brief "car-car", "car-wall", "car-obstacle", "car-block", "block-block", "block-wall", "block-obstacle". */
    const char *toString(ContactKind kind);

    /** \brief Whether a contact of this kind fails a trial (car-car, car-wall, car-obstacle, block-block). */
    bool failsTrial(ContactKind kind);

    /** \brief The start of one contact episode between two bodies. */
    struct ContactEvent
    {
        double time{0.0};
        ContactKind kind{ContactKind::CarCar};
        /** \brief The car (or, for block-* kinds, the block) that made the contact. */
        int first{-1};
        /** \brief The other car or block; the obstacle's index for *-obstacle kinds; -1 for walls. */
        int second{-1};
    };

    /** \brief The first collision of a car. */
    struct SimulatorCollision
    {
        double time{std::numeric_limits<double>::quiet_NaN()};
        int carA{-1};
        /** \brief The other car, or -1 for a static obstacle or the arena's wall. */
        int carB{-1};
    };

    /** \brief A fast, deterministic, I/O-free 2-D simulator of PuSHR: n car-like robots with the exact
        rear-axle kinematic model (integrateControl) and optional actuation error, and m square blocks moved
        by quasistatic pushing (BlockContact.h), all with the scenario's one physics (SimulatorParameters).
        A block is a body, not a passenger: a car moves it only through contact, rigidly while the car's
        motion lies in the stable set of the line contact, and otherwise it slides along the bumper or
        pivots off a corner and is lost. Any face of a car pushes (a car never passes through a block).

        Solid things: the arena (setArena(): the workspace grown by its margin) has walls, and static
        obstacles (setObstacles()) are solid. A car whose body would enter a wall or an obstacle stays where
        it was (it is blocked, and the contact is recorded); so does one whose push would drive a block into
        a wall or an obstacle (the block stops). A pushed block that meets another block pushes it with the
        same quasistatic contact model, or, if that block cannot move, stops. Every contact episode is
        recorded as a ContactEvent; car-car, car-wall, car-obstacle and block-block contacts fail a trial,
        and the simulation then stops (by default).

        Cars follow commands held for one control period (default 20 Hz), integrated in substeps. The
        simulated time advances without any waiting, so a trial runs thousands of times faster than real
        time. */
    class Simulator
    {
    public:
        /** \brief \e seed drives the actuation noise. Throws std::invalid_argument on unusable parameters. */
        explicit Simulator(SimulatorParameters parameters = {}, std::uint64_t seed = 0);

        /** \brief Adds a car at a rear-axle pose; returns its index. */
        std::size_t addCar(const Pose2 &pose, const ActuationError &error = {});

        /** \brief Adds a square block of side \e size centred at \e pose; returns its index. */
        std::size_t addBlock(const Pose2 &pose, double size = 0.1);

        /** \brief The static obstacles (boxes and discs of \e environment; its bounds are ignored). */
        void setObstacles(const Environment &environment);

        /** \brief The arena whose walls no car body or block crosses. Without one there are no walls. */
        void setArena(const WorkspaceBounds &arena);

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

        /** \brief Whether a contact that fails a trial happened (failsTrial()), and the first one. */
        bool hasCollision() const { return collision_.carA >= 0 || failedEvent_ >= 0; }
        const SimulatorCollision &collision() const { return collision_; }

        /** \brief Every contact episode so far, in order. */
        const std::vector<ContactEvent> &contactEvents() const { return events_; }

        /** \brief The first contact that fails a trial, if any. */
        const ContactEvent *firstFailingContact() const
        {
            return failedEvent_ >= 0 ? &events_[static_cast<std::size_t>(failedEvent_)] : nullptr;
        }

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
            /** The block's motion in the current physics step (zero when it rests). */
            RigidMotion motion;
        };

        void pushBlocks(double duration);
        void checkCollisions();
        /** Keeps blocks out of walls, obstacles and each other after a physics step; a block that cannot go
            where it was pushed stays, and so does its pusher. */
        void resolveBlockContacts(const std::vector<Pose2> &carsBefore, const std::vector<Pose2> &blocksBefore,
                                  double duration);
        /** Whether a box meets a wall (-1) or an obstacle (its index; discs after boxes), or neither (-2). */
        int boxObstruction(const BoxFrame &box) const;
        /** Whether a block's box at its pose meets a wall (-1) or an obstacle (its index), or neither (-2). */
        int blockObstruction(std::size_t block) const;
        /** Whether a car's body at its pose meets a wall (-1) or an obstacle (its index), or neither (-2). */
        int carObstruction(std::size_t car) const;
        /** Records the start of a contact episode between \e first and \e second of \e kind. */
        void noteContact(ContactKind kind, int first, int second);
        /** Ends the episodes whose bodies have been apart for a while (called once per physics step). */
        void endEpisodes();

        SimulatorParameters parameters_;
        Footprint carBody_;
        double substepDuration_;
        std::mt19937_64 random_;
        std::vector<Car> cars_;
        std::vector<BlockBody> blocks_;
        std::vector<BoxFrame> obstacleBoxes_;
        std::vector<Circle> obstacleCircles_;
        bool hasArena_{false};
        WorkspaceBounds arena_;
        std::vector<ContactEvent> events_;
        int failedEvent_{-1};
        /** A contact going on: (kind, first, second) and when it was last seen. */
        struct Episode
        {
            std::array<int, 3> key;
            double lastSeen{0.0};
        };
        std::vector<Episode> episodes_;
        std::uint64_t substepCount_{0};
        SimulatorCollision collision_;
        double minCarDistance_{std::numeric_limits<double>::infinity()};
        std::size_t unresolvedContacts_{0};
    };
}  // namespace ompl_pushr

#endif
