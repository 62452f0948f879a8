// The simulator's solid things: arena walls, static obstacles and blocks that meet each other. Each rule
// is checked on a hand-made situation whose outcome follows from the geometry.
#include <cmath>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ompl_pushr/sim/Simulator.h"

using namespace ompl_pushr;

namespace
{
    constexpr double kBlockSize = 0.1;

    /** Drives every car with \e control for \e seconds (or until the simulation stops at a collision). */
    void drive(Simulator &simulator, const CarControl &control, double seconds)
    {
        const auto periods = static_cast<int>(std::lround(seconds * simulator.getParameters().controlRate));
        for (int k = 0; k < periods; ++k)
            simulator.step(std::vector<CarControl>(simulator.carCount(), control));
    }

    bool hasEvent(const Simulator &simulator, ContactKind kind)
    {
        for (const ContactEvent &event : simulator.contactEvents())
            if (event.kind == kind)
                return true;
        return false;
    }

    /** Where a block on the bumper of a car at \e car sits. */
    Pose2 onBumper(const Pose2 &car)
    {
        return CarGeometry{}.blockOnBumper(car, kBlockSize);
    }
}  // namespace

class SolidWorldTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(SolidWorldTest, ACarCannotCrossAWall)
{
    // Facing the wall x = 2 with the bumper 0.5 m short of it: after 0.5 m the body touches it.
    SimulatorParameters parameters;
    parameters.stopAtCollision = false;
    Simulator simulator(parameters);
    simulator.setArena({-2.0, -2.0, 2.0, 2.0});
    simulator.addCar({2.0 - 0.38 - 0.5, 0.0, 0.0});
    drive(simulator, {0.4, 0.0}, 4.0);
    // The bumper never passes the wall (it stops within one physics step of 4 mm of it).
    EXPECT_LE(simulator.carPose(0).x + 0.38, 2.0 + 1e-9);
    EXPECT_GT(simulator.carPose(0).x + 0.38, 2.0 - 0.01);
    ASSERT_TRUE(simulator.hasCollision());
    ASSERT_NE(simulator.firstFailingContact(), nullptr);
    EXPECT_EQ(simulator.firstFailingContact()->kind, ContactKind::CarWall);
    EXPECT_NEAR(simulator.firstFailingContact()->time, 0.5 / 0.4, 0.02);
    // One episode, not one event per step against the wall.
    std::size_t wallEvents = 0;
    for (const ContactEvent &event : simulator.contactEvents())
        wallEvents += event.kind == ContactKind::CarWall ? 1 : 0;
    EXPECT_EQ(wallEvents, 1u);
}

TEST_F(SolidWorldTest, ACarCannotDriveThroughAnObstacle)
{
    SimulatorParameters parameters;
    parameters.stopAtCollision = false;
    Simulator simulator(parameters);
    Environment environment;
    environment.boxObstacles.push_back({1.5, 0.0, 0.0, 0.2, 0.5});  // its near face at x = 1.3
    simulator.setObstacles(environment);
    simulator.addCar({0.0, 0.0, 0.0});
    drive(simulator, {0.4, 0.0}, 6.0);
    EXPECT_LE(simulator.carPose(0).x + 0.38, 1.3 + 1e-9);
    ASSERT_NE(simulator.firstFailingContact(), nullptr);
    EXPECT_EQ(simulator.firstFailingContact()->kind, ContactKind::CarObstacle);
    EXPECT_EQ(simulator.firstFailingContact()->second, 0);
}

TEST_F(SolidWorldTest, APushedBlockMeetingAnotherBlockMovesItAndFailsTheTrial)
{
    // The pushed block is driven straight into a second block lying 0.3 m ahead of it, square to it: the
    // second block is shoved along (a rigid contact), and the contact is reported as failing.
    SimulatorParameters parameters;
    parameters.stopAtCollision = false;
    Simulator simulator(parameters);
    const Pose2 car{0.0, 0.0, 0.0};
    simulator.addCar(car);
    const Pose2 first = onBumper(car);
    simulator.addBlock(first, kBlockSize);
    const Pose2 second{first.x + 0.3, 0.0, 0.0};
    simulator.addBlock(second, kBlockSize);
    drive(simulator, {0.4, 0.0}, 2.0);  // 0.8 m: 0.2 m to close the gap, then 0.6 m of pushing both
    EXPECT_TRUE(hasEvent(simulator, ContactKind::CarBlock));
    EXPECT_TRUE(hasEvent(simulator, ContactKind::BlockBlock));
    ASSERT_NE(simulator.firstFailingContact(), nullptr);
    EXPECT_EQ(simulator.firstFailingContact()->kind, ContactKind::BlockBlock);
    EXPECT_GT(simulator.blockPose(1).x - second.x, 0.4);  // moved most of the remaining 0.6 m
    // The blocks never interpenetrate.
    EXPECT_GT(signedDistance(simulator.blockBox(0), simulator.blockBox(1)), -2e-3);
}

TEST_F(SolidWorldTest, ABlockAgainstAWallStopsItsPusher)
{
    // The block lies 0.2 m from the wall; the pusher drives on, but neither block nor car passes it.
    SimulatorParameters parameters;
    parameters.stopAtCollision = false;
    Simulator simulator(parameters);
    simulator.setArena({-2.0, -2.0, 1.0, 2.0});
    const Pose2 car{1.0 - 0.2 - kBlockSize - 0.38, 0.0, 0.0};
    simulator.addCar(car);
    simulator.addBlock(onBumper(car), kBlockSize);
    drive(simulator, {0.4, 0.0}, 2.0);
    EXPECT_LE(simulator.blockPose(0).x + 0.5 * kBlockSize, 1.0 + 1e-9);
    EXPECT_GT(simulator.blockPose(0).x + 0.5 * kBlockSize, 1.0 - 0.01);
    EXPECT_TRUE(hasEvent(simulator, ContactKind::BlockWall));
    // The pusher is held behind its block: no penetration of the block, nothing through the wall.
    EXPECT_GT(signedDistance(simulator.carBox(0), simulator.blockBox(0)), -2e-3);
    EXPECT_FALSE(hasEvent(simulator, ContactKind::CarWall));
    // A block meeting a wall is not itself a failure: the block ending off its goal is.
    EXPECT_EQ(simulator.firstFailingContact(), nullptr);
}

TEST_F(SolidWorldTest, ContactKindsThatFailATrial)
{
    EXPECT_TRUE(failsTrial(ContactKind::CarCar));
    EXPECT_TRUE(failsTrial(ContactKind::CarWall));
    EXPECT_TRUE(failsTrial(ContactKind::CarObstacle));
    EXPECT_TRUE(failsTrial(ContactKind::BlockBlock));
    EXPECT_FALSE(failsTrial(ContactKind::CarBlock));
    EXPECT_FALSE(failsTrial(ContactKind::BlockWall));
    EXPECT_FALSE(failsTrial(ContactKind::BlockObstacle));
    EXPECT_STREQ(toString(ContactKind::BlockBlock), "block-block");
}
