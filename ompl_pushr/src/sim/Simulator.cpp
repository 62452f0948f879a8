#include "ompl_pushr/sim/Simulator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_pushr
{
    namespace
    {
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

    BoxFrame Simulator::blockBox(std::size_t block) const
    {
        const BlockBody &body = blocks_[block];
        return makeBoxFrame(OrientedBox{body.pose.x, body.pose.y, body.pose.yaw, 0.5 * body.size, 0.5 * body.size});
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

        for (unsigned s = 0; s < parameters_.substeps; ++s)
        {
            pushBlocks(substepDuration_);
            for (Car &car : cars_)
                car.pose = integrateControl(car.pose, car.applied, substepDuration_, parameters_.physics.car.wheelbase);
            ++substepCount_;
            checkCollisions();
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
                block.pose = integrateRigidMotion(block.pose, push.block, duration);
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
                if (!hasCollision() && footprintsOverlap(carBody_, cars_[a].pose, carBody_, cars_[b].pose))
                    collision_ = {time(), static_cast<int>(a), static_cast<int>(b)};
            }
            if (hasCollision() || (obstacleBoxes_.empty() && obstacleCircles_.empty()))
                continue;
            const BoxFrame body = makeBoxFrame(carBody_, cars_[a].pose);
            bool hit = false;
            for (const BoxFrame &box : obstacleBoxes_)
                hit = hit || (!boundingCirclesDisjoint(body, box) && overlaps(body, box));
            for (const Circle &circle : obstacleCircles_)
                hit = hit || overlaps(body, circle);
            if (hit)
                collision_ = {time(), static_cast<int>(a), -1};
        }
    }
}  // namespace ompl_pushr
