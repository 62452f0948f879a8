#include "ompl_pushr/sim/Simulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_pushr
{
    namespace
    {
        /** Depth two blocks in a rigid push may share from rounding, metres. */
        constexpr double kPenetrationSlack = 1e-4;
        /** Bodies apart for longer than this end a contact episode, seconds. */
        constexpr double kEpisodeGap = 0.1;

        void require(bool ok, const std::string &message)
        {
            if (!ok)
                throw std::invalid_argument("Simulator: " + message);
        }

        bool finitePose(const Pose2 &pose)
        {
            return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw);
        }
    }  // namespace

    const char *toString(ContactKind kind)
    {
        switch (kind)
        {
            case ContactKind::CarCar:
                return "car-car";
            case ContactKind::CarWall:
                return "car-wall";
            case ContactKind::CarObstacle:
                return "car-obstacle";
            case ContactKind::CarBlock:
                return "car-block";
            case ContactKind::BlockBlock:
                return "block-block";
            case ContactKind::BlockWall:
                return "block-wall";
            case ContactKind::BlockObstacle:
                return "block-obstacle";
        }
        return "unknown";
    }

    bool failsTrial(ContactKind kind)
    {
        return kind == ContactKind::CarCar || kind == ContactKind::CarWall || kind == ContactKind::CarObstacle ||
               kind == ContactKind::BlockBlock;
    }

    Simulator::Simulator(SimulatorParameters parameters, std::uint64_t seed) : parameters_(parameters), random_(seed)
    {
        require(std::isfinite(parameters_.controlRate) && parameters_.controlRate > 0.0,
                "controlRate must be finite and positive");
        require(parameters_.substeps >= 1, "substeps must be at least 1");
        const CarGeometry &car = parameters_.physics.car;
        require(std::isfinite(car.wheelbase) && car.wheelbase > 0.0, "wheelbase must be finite and positive");
        carBody_ = Footprint::body(car);
        require(std::isfinite(carBody_.front) && std::isfinite(carBody_.back) && carBody_.length() > 0.0 &&
                    std::isfinite(carBody_.halfWidth) && carBody_.halfWidth > 0.0,
                "the car body must be a finite box of positive size");
        const ContactModel &contact = parameters_.physics.contact;
        require(std::isfinite(contact.bumperFriction) && contact.bumperFriction >= 0.0,
                "bumperFriction must be finite and non-negative");
        require(std::isfinite(parameters_.contactTolerance) && parameters_.contactTolerance > 0.0,
                "contactTolerance must be finite and positive");
        substepDuration_ = 1.0 / (parameters_.controlRate * parameters_.substeps);
    }

    std::size_t Simulator::addCar(const Pose2 &pose, const ActuationError &error)
    {
        require(finitePose(pose), "car pose is not finite");
        require(std::isfinite(error.speedGain) && std::isfinite(error.steeringOffset) &&
                    std::isfinite(error.speedNoise) && error.speedNoise >= 0.0 && std::isfinite(error.steeringNoise) &&
                    error.steeringNoise >= 0.0,
                "actuation error must be finite (noise non-negative)");
        cars_.push_back({{pose.x, pose.y, normalizeAngle(pose.yaw)}, error, {}, {}});
        return cars_.size() - 1;
    }

    std::size_t Simulator::addBlock(const Pose2 &pose, double size)
    {
        require(finitePose(pose), "block pose is not finite");
        require(std::isfinite(size) && size > 0.0, "block size must be finite and positive");
        StablePushing::Parameters physics =
            StablePushing::forCar(parameters_.physics.car, parameters_.physics.contact, size);
        physics.bumperFriction = 1.0;  // only c = m_max / f_max is needed, which friction does not change
        BlockBody block;
        block.pose = {pose.x, pose.y, normalizeAngle(pose.yaw)};
        block.size = size;
        block.limitSurfaceRadius = StablePushing(physics).limitSurfaceRadius();
        blocks_.push_back(block);
        return blocks_.size() - 1;
    }

    void Simulator::setObstacles(const Environment &environment)
    {
        obstacleBoxes_.clear();
        for (const OrientedBox &box : environment.boxObstacles)
            obstacleBoxes_.push_back(makeBoxFrame(box));
        obstacleCircles_ = environment.circleObstacles;
    }

    void Simulator::setArena(const WorkspaceBounds &arena)
    {
        require(std::isfinite(arena.minX) && std::isfinite(arena.minY) && std::isfinite(arena.maxX) &&
                    std::isfinite(arena.maxY) && arena.maxX > arena.minX && arena.maxY > arena.minY,
                "the arena must be a finite rectangle");
        arena_ = arena;
        hasArena_ = true;
    }

    BoxFrame Simulator::blockBox(std::size_t block) const
    {
        const BlockBody &body = blocks_[block];
        return makeBoxFrame(OrientedBox::square(body.pose, body.size));
    }

    int Simulator::boxObstruction(const BoxFrame &box) const
    {
        if (hasArena_ && !insideBounds(box, arena_, 0.0))
            return -1;
        for (std::size_t k = 0; k < obstacleBoxes_.size(); ++k)
            if (!boundingCirclesDisjoint(box, obstacleBoxes_[k]) && overlaps(box, obstacleBoxes_[k]))
                return static_cast<int>(k);
        for (std::size_t k = 0; k < obstacleCircles_.size(); ++k)
            if (overlaps(box, obstacleCircles_[k]))
                return static_cast<int>(obstacleBoxes_.size() + k);
        return -2;
    }

    int Simulator::blockObstruction(std::size_t block) const
    {
        return boxObstruction(blockBox(block));
    }

    int Simulator::carObstruction(std::size_t car) const
    {
        return boxObstruction(carBox(car));
    }

    void Simulator::noteContact(ContactKind kind, int first, int second)
    {
        const std::array<int, 3> key{static_cast<int>(kind), first, second};
        for (Episode &episode : episodes_)
            if (episode.key == key)
            {
                episode.lastSeen = time();  // the episode goes on
                return;
            }
        episodes_.push_back({key, time()});
        events_.push_back({time(), kind, first, second});
        if (failedEvent_ < 0 && failsTrial(kind))
            failedEvent_ = static_cast<int>(events_.size()) - 1;
    }

    void Simulator::endEpisodes()
    {
        // Bodies pushed along in lock-step touch and part by a hair from step to step; an episode ends once
        // its bodies have been apart for longer than that.
        const double now = time();
        episodes_.erase(std::remove_if(episodes_.begin(), episodes_.end(),
                                       [now](const Episode &episode) { return now - episode.lastSeen > kEpisodeGap; }),
                        episodes_.end());
    }

    void Simulator::step(const std::vector<CarControl> &commands)
    {
        if (commands.size() != cars_.size())
            throw std::invalid_argument("Simulator: " + std::to_string(commands.size()) + " commands for " +
                                        std::to_string(cars_.size()) + " cars");
        if (hasCollision() && parameters_.stopAtCollision)
            return;

        for (std::size_t i = 0; i < cars_.size(); ++i)
        {
            Car &car = cars_[i];
            car.pending.push_back(commands[i]);
            CarControl delayed;
            if (car.pending.size() > car.error.commandDelay)
            {
                delayed = car.pending.front();
                car.pending.pop_front();
            }
            // Draw both every period (even when unused) so that one car's noise never shifts another's.
            std::normal_distribution<double> gaussian(0.0, 1.0);
            const double speedNoise = gaussian(random_);
            const double steeringNoise = gaussian(random_);
            car.applied.speed = car.error.speedGain * delayed.speed + car.error.speedNoise * speedNoise;
            car.applied.steering =
                delayed.steering + car.error.steeringOffset + car.error.steeringNoise * steeringNoise;
        }

        std::vector<Pose2> carsBefore(cars_.size()), blocksBefore(blocks_.size());
        for (unsigned s = 0; s < parameters_.substeps; ++s)
        {
            for (std::size_t i = 0; i < cars_.size(); ++i)
                carsBefore[i] = cars_[i].pose;
            for (std::size_t j = 0; j < blocks_.size(); ++j)
                blocksBefore[j] = blocks_[j].pose;
            pushBlocks(substepDuration_);
            for (Car &car : cars_)
                car.pose = integrateControl(car.pose, car.applied, substepDuration_, parameters_.physics.car.wheelbase);
            ++substepCount_;
            resolveBlockContacts(carsBefore, blocksBefore, substepDuration_);
            checkCollisions();
            // A car blocked by a wall or an obstacle stays where it was.
            for (std::size_t i = 0; i < cars_.size(); ++i)
                if (carObstruction(i) != -2)
                    cars_[i].pose = carsBefore[i];
            endEpisodes();
            if (hasCollision() && parameters_.stopAtCollision)
                return;
        }
    }

    void Simulator::pushBlocks(double duration)
    {
        const double tolerance = parameters_.contactTolerance;
        for (std::size_t j = 0; j < blocks_.size(); ++j)
        {
            BlockBody &block = blocks_[j];
            block.mode = PushMode::Free;
            block.pusher = -1;
            block.motion = {};
            for (std::size_t i = 0; i < cars_.size(); ++i)
            {
                const Car &car = cars_[i];
                const BoxFrame carFrame = makeBoxFrame(carBody_, car.pose);
                const BoxFrame blockFrame = blockBox(j);
                const double dx = carFrame.centerX - blockFrame.centerX;
                const double dy = carFrame.centerY - blockFrame.centerY;
                const double reach = carFrame.boundingRadius + blockFrame.boundingRadius + tolerance;
                if (dx * dx + dy * dy > reach * reach)
                    continue;
                const BlockContactManifold contact = findBlockContact(carFrame, blockFrame, tolerance);
                if (contact.count == 0)
                    continue;
                const double curvature = std::tan(car.applied.steering) / parameters_.physics.car.wheelbase;
                const QuasistaticPush push = solveQuasistaticPush(
                    contact, block.pose.x, block.pose.y, carMotion(car.pose, car.applied.speed, curvature),
                    parameters_.physics.contact.bumperFriction, block.limitSurfaceRadius, duration);
                if (push.mode == PushMode::Unresolved)
                    ++unresolvedContacts_;
                if (push.mode == PushMode::Free)
                    continue;
                noteContact(ContactKind::CarBlock, static_cast<int>(i), static_cast<int>(j));
                block.pose = integrateRigidMotion(block.pose, push.block, duration);
                block.motion = push.block;
                block.mode = push.mode;
                block.pusher = static_cast<int>(i);
            }
        }
    }

    void Simulator::checkCollisions()
    {
        for (std::size_t a = 0; a < cars_.size(); ++a)
        {
            for (std::size_t b = a + 1; b < cars_.size(); ++b)
            {
                minCarDistance_ = std::min(minCarDistance_, distanceXY(cars_[a].pose, cars_[b].pose));
                if (footprintsOverlap(carBody_, cars_[a].pose, carBody_, cars_[b].pose))
                {
                    noteContact(ContactKind::CarCar, static_cast<int>(a), static_cast<int>(b));
                    if (collision_.carA < 0)
                        collision_ = {time(), static_cast<int>(a), static_cast<int>(b)};
                }
            }
            const int obstruction = carObstruction(a);
            if (obstruction == -2)
                continue;
            noteContact(obstruction == -1 ? ContactKind::CarWall : ContactKind::CarObstacle, static_cast<int>(a),
                        obstruction);
            if (collision_.carA < 0)
                collision_ = {time(), static_cast<int>(a), -1};
        }
    }

    void Simulator::resolveBlockContacts(const std::vector<Pose2> &carsBefore, const std::vector<Pose2> &blocksBefore,
                                         double duration)
    {
        // Undoes a block's move and its pusher's: the car cannot push where the block cannot go.
        auto hold = [&](std::size_t j)
        {
            BlockBody &block = blocks_[j];
            block.pose = blocksBefore[j];
            block.motion = {};
            if (block.pusher >= 0)
                cars_[static_cast<std::size_t>(block.pusher)].pose = carsBefore[static_cast<std::size_t>(block.pusher)];
        };
        for (std::size_t j = 0; j < blocks_.size(); ++j)
        {
            BlockBody &block = blocks_[j];
            if (block.mode == PushMode::Free)
                continue;
            if (const int obstruction = blockObstruction(j); obstruction != -2)
            {
                noteContact(obstruction == -1 ? ContactKind::BlockWall : ContactKind::BlockObstacle,
                            static_cast<int>(j), obstruction);
                hold(j);
                continue;
            }
            for (std::size_t k = 0; k < blocks_.size(); ++k)
            {
                if (k == j)
                    continue;
                const BoxFrame mover = blockBox(j);
                const BoxFrame other = blockBox(k);
                if (boundingCirclesDisjoint(mover, other) || !overlaps(mover, other))
                    continue;
                noteContact(ContactKind::BlockBlock, static_cast<int>(j), static_cast<int>(k));
                // The moving block pushes the other one with the same contact model; the solver undoes the
                // penetration of this step, so the other block moves on with it.
                BlockBody &pushed = blocks_[k];
                const BlockContactManifold contact = findBlockContact(mover, other, parameters_.contactTolerance);
                const QuasistaticPush push =
                    contact.count == 0 ? QuasistaticPush{}
                                       : solveQuasistaticPush(contact, pushed.pose.x, pushed.pose.y, block.motion,
                                                              parameters_.physics.contact.bumperFriction,
                                                              pushed.limitSurfaceRadius, duration);
                const Pose2 otherBefore = pushed.pose;
                if (push.mode != PushMode::Free)
                    pushed.pose = integrateRigidMotion(pushed.pose, push.block, duration);
                const BoxFrame moved = blockBox(k);
                // Touching is fine (the push keeps them in contact); penetrating is not.
                bool free = push.mode != PushMode::Free && blockObstruction(k) == -2 &&
                            signedDistance(mover, moved) > -kPenetrationSlack;
                for (std::size_t m = 0; free && m < blocks_.size(); ++m)
                    free = m == j || m == k || boundingCirclesDisjoint(moved, blockBox(m)) ||
                           !overlaps(moved, blockBox(m));
                if (!free)
                {
                    pushed.pose = otherBefore;
                    hold(j);
                    break;
                }
            }
        }
    }
}  // namespace ompl_pushr
