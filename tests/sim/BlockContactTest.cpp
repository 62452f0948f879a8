#include <gtest/gtest.h>

#include <cmath>

#include <ompl/util/Console.h>

#include "ompl_pushr/sim/BlockContact.h"
#include "ompl_pushr/sim/Simulator.h"
#include "ompl_pushr/state_spaces/StablePushing.h"

using namespace ompl_pushr;

namespace
{
    /** One car with a block touching the middle of its bumper, driven at constant speed and steering. */
    struct PushRun
    {
        Pose2 startRelative;
        Pose2 finalRelative;
        Pose2 finalBlock;
        Pose2 finalCar;
        double deepestPenetration{0.0};
        unsigned stickSteps{0};
        unsigned steps{0};
    };

    PushRun pushWithConstantSteering(double steering, double seconds, SimulatorParameters parameters = {},
                                     double lateralOffset = 0.0)
    {
        Simulator simulator(parameters);
        const Pose2 carStart{0.0, 0.0, 0.0};
        simulator.addCar(carStart);
        const double ahead = parameters.physics.car.bumperAhead + 0.05;
        simulator.addBlock({ahead, lateralOffset, 0.0}, 0.1);
        PushRun run;
        run.startRelative = relativePose(carStart, simulator.blockPose(0));
        const auto periods = static_cast<int>(std::lround(seconds * parameters.controlRate));
        for (int k = 0; k < periods; ++k)
        {
            simulator.step({{0.4, steering}});
            run.deepestPenetration =
                std::min(run.deepestPenetration, signedDistance(simulator.carBox(0), simulator.blockBox(0)));
            run.stickSteps += simulator.blockMode(0) == PushMode::Stick ? 1 : 0;
            ++run.steps;
        }
        run.finalCar = simulator.carPose(0);
        run.finalBlock = simulator.blockPose(0);
        run.finalRelative = relativePose(run.finalCar, run.finalBlock);
        return run;
    }

    /** The limit StablePushing's closed form gives for the simulator's geometry and friction. */
    double closedFormLimit(const SimulatorParameters &parameters)
    {
        return parameters.physics.stableSteeringLimit(0.1);
    }

    double drift(const PushRun &run)
    {
        return std::hypot(run.finalRelative.x - run.startRelative.x, run.finalRelative.y - run.startRelative.y);
    }
}  // namespace

class BlockContactTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(BlockContactTest, StraightPushKeepsTheBlockOnTheBumper)
{
    const PushRun run = pushWithConstantSteering(0.0, 5.0);
    EXPECT_NEAR(run.finalBlock.x, 2.0 + 0.43, 1e-6);  // bumper 0.38 m ahead + half the block
    EXPECT_NEAR(run.finalBlock.y, 0.0, 1e-9);
    EXPECT_LT(drift(run), 1e-6);
    EXPECT_EQ(run.stickSteps, run.steps);
    EXPECT_GT(run.deepestPenetration, -1e-6);
}

TEST_F(BlockContactTest, StableLimitMatchesTheClosedForm)
{
    // The simulator's contact mechanics and StablePushing's closed form are independent derivations of the
    // same limit-surface model: just inside the limit the block rides rigidly, just outside it slides.
    for (double friction : {0.3, 0.4})
    {
        SimulatorParameters parameters;
        parameters.physics.contact.bumperFriction = friction;
        const double limit = closedFormLimit(parameters);
        SCOPED_TRACE("mu = " + std::to_string(friction) + ", limit " + std::to_string(limit));
        const PushRun inside = pushWithConstantSteering(limit - 0.01, 4.0, parameters);
        EXPECT_LT(drift(inside), 1e-5);
        EXPECT_EQ(inside.stickSteps, inside.steps);
        const PushRun outside = pushWithConstantSteering(limit + 0.02, 4.0, parameters);
        EXPECT_GT(drift(outside), 0.01);
        EXPECT_LT(outside.stickSteps, outside.steps / 2);
    }
    // The default physics is the paper's pushing limit.
    EXPECT_NEAR(closedFormLimit(SimulatorParameters{}), 0.17, 1e-9);
}

TEST_F(BlockContactTest, ABlockPushedBeyondItsStableLimitIsLost)
{
    // The free profile's tightest turn while "pushing": the block slides off the bumper and is left behind.
    const PushRun lost = pushWithConstantSteering(0.38, 5.0);
    const Pose2 rigid = composePoses(lost.finalCar, lost.startRelative);
    EXPECT_GT(std::hypot(lost.finalBlock.x - rigid.x, lost.finalBlock.y - rigid.y), 0.3);
    // It is no longer on the bumper, and it never went through the car.
    EXPECT_GT(std::hypot(lost.finalRelative.x - lost.startRelative.x, lost.finalRelative.y - lost.startRelative.y),
              0.2);
    EXPECT_GT(lost.deepestPenetration, -2e-3);
}

TEST_F(BlockContactTest, CarDrivingAwayLeavesTheBlock)
{
    Simulator simulator;
    simulator.addCar({0.0, 0.0, 0.0});
    simulator.addBlock({0.45, 0.0, 0.0});
    for (int k = 0; k < 20; ++k)
        simulator.step({{-0.4, 0.2}});
    EXPECT_EQ(simulator.blockPose(0).x, 0.45);
    EXPECT_EQ(simulator.blockPose(0).y, 0.0);
    EXPECT_EQ(simulator.blockMode(0), PushMode::Free);
}

TEST_F(BlockContactTest, AnyFaceOfTheCarPushesAndNothingPassesThroughIt)
{
    // The bumper's corner catches the block's edge: the block turns and is shoved aside.
    const PushRun run = pushWithConstantSteering(0.0, 4.0, SimulatorParameters{}, 0.16);
    EXPECT_GT(run.deepestPenetration, -2e-3);
    EXPECT_GT(std::fabs(run.finalBlock.yaw), 0.05);
    EXPECT_GT(run.finalBlock.x, 0.5);

    auto sweep = [](const Pose2 &blockStart, const CarControl &control, double &deepest)
    {
        Simulator simulator;
        simulator.addCar({0.0, 0.0, 0.0});
        simulator.addBlock(blockStart);
        deepest = 0.0;
        for (int k = 0; k < 40; ++k)
        {
            simulator.step({control});
            deepest = std::min(deepest, signedDistance(simulator.carBox(0), simulator.blockBox(0)));
        }
        EXPECT_EQ(simulator.unresolvedContacts(), 0u);
        return simulator.blockPose(0);
    };
    double deepest;
    // Turning right, the car's right side swings into a block 1.5 cm beside it.
    const Pose2 besideStart{0.25, -0.2, 0.0};
    const Pose2 beside = sweep(besideStart, {0.4, -0.38}, deepest);
    EXPECT_GT(deepest, -2e-3);
    EXPECT_GT(std::hypot(beside.x - besideStart.x, beside.y - besideStart.y), 0.03);
    // Reversing into a block behind it, the back pushes it.
    const Pose2 behindStart{-0.15, 0.05, 0.2};
    const Pose2 behind = sweep(behindStart, {-0.4, 0.2}, deepest);
    EXPECT_GT(deepest, -2e-3);
    EXPECT_LT(behind.x, -0.6);
}

TEST_F(BlockContactTest, SolverModes)
{
    const BoxFrame car = makeBoxFrame(Footprint{0.40, 0.08, 0.135}, {0.0, 0.0, 0.0});
    const BoxFrame block = makeBoxFrame(OrientedBox{0.45, 0.0, 0.0, 0.05, 0.05});
    const BlockContactManifold contact = findBlockContact(car, block, 0.01);
    ASSERT_EQ(contact.count, 2u);
    EXPECT_NEAR(contact.normalX, 1.0, 1e-12);
    EXPECT_NEAR(std::fabs(contact.pointY[0] - contact.pointY[1]), 0.1, 1e-12);
    const double c = std::sqrt(2.0) * 0.1 / 3.0;

    // Straight ahead: rigid.
    const QuasistaticPush ahead = solveQuasistaticPush(contact, 0.45, 0.0, carMotion({}, 0.4, 0.0), 0.4, c, 0.01);
    EXPECT_EQ(ahead.mode, PushMode::Stick);
    EXPECT_NEAR(ahead.block.vx, 0.4, 1e-12);
    EXPECT_NEAR(ahead.block.vy, 0.0, 1e-12);
    EXPECT_NEAR(ahead.block.omega, 0.0, 1e-12);

    // Backing away: the block stays.
    EXPECT_EQ(solveQuasistaticPush(contact, 0.45, 0.0, carMotion({}, -0.4, 0.0), 0.4, c, 0.01).mode, PushMode::Free);

    // A tight turn: slides along the bumper, rotating with the car.
    const QuasistaticPush tight = solveQuasistaticPush(contact, 0.45, 0.0, carMotion({}, 0.4, 3.0), 0.4, c, 0.01);
    EXPECT_EQ(tight.mode, PushMode::Slide);
    EXPECT_NEAR(tight.block.omega, 1.2, 1e-9);
    EXPECT_LT(tight.block.vy, 1.2 * 0.45);  // lags behind the rigid velocity omega * D

    // Pushing one corner only: the block pivots (turns away from the pushed corner).
    const BoxFrame corner = makeBoxFrame(OrientedBox{0.45, 0.16, 0.0, 0.05, 0.05});
    const BlockContactManifold oneEnd = findBlockContact(car, corner, 0.01);
    ASSERT_EQ(oneEnd.count, 2u);  // the block's face is clipped at the bumper's corner
    const QuasistaticPush edge = solveQuasistaticPush(oneEnd, 0.45, 0.16, carMotion({}, 0.4, 0.0), 0.4, c, 0.01);
    EXPECT_EQ(edge.mode, PushMode::Pivot);
    EXPECT_GT(edge.block.omega, 0.0);

    // A gap larger than the car's travel in the step: nothing happens yet.
    const BoxFrame gapped = makeBoxFrame(OrientedBox{0.458, 0.0, 0.0, 0.05, 0.05});
    const BlockContactManifold early = findBlockContact(car, gapped, 0.01);
    ASSERT_EQ(early.count, 2u);
    EXPECT_NEAR(early.gap[0], 0.008, 1e-12);
    EXPECT_EQ(solveQuasistaticPush(early, 0.458, 0.0, carMotion({}, 0.4, 0.0), 0.4, c, 0.01).mode, PushMode::Free);
    // ... but a longer step closes it and pushes by the rest.
    const QuasistaticPush later = solveQuasistaticPush(early, 0.458, 0.0, carMotion({}, 0.4, 0.0), 0.4, c, 0.04);
    EXPECT_EQ(later.mode, PushMode::Stick);
    EXPECT_NEAR(later.block.vx * 0.04, 0.4 * 0.04 - 0.008, 1e-12);
}
