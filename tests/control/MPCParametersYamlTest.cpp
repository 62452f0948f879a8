#include <gtest/gtest.h>

#include <string>

#include <ompl/util/Console.h>

#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/MPCParametersYaml.h"

using namespace ompl_pushr;

namespace
{
    void expectSame(const MPCParameters &a, const MPCParameters &b)
    {
        EXPECT_EQ(mpcParametersToYaml(a), mpcParametersToYaml(b));
    }

    /** The key an InputError names for \e text. */
    std::string rejectedKey(const std::string &text)
    {
        try
        {
            parseMPCParameters(text, "test.yaml");
        }
        catch (const InputError &error)
        {
            EXPECT_EQ(error.file(), "test.yaml");
            return error.key();
        }
        ADD_FAILURE() << "accepted: " << text;
        return "";
    }
}  // namespace

class MPCParametersYamlTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(MPCParametersYamlTest, BundledFileHoldsTheDefaults)
{
    // data/config/mpc.yaml documents the defaults; it must not drift from MPCParameters{}.
    expectSame(loadMPCParameters(std::string(OMPL_PUSHR_SOURCE_DIR) + "/data/config/mpc.yaml"), MPCParameters{});
}

TEST_F(MPCParametersYamlTest, ReadsWhatItWritesAndKeepsDefaultsForMissingKeys)
{
    MPCParameters custom;
    custom.crossTrackWeight = 150.5;
    custom.rolloutCount = 40;
    custom.crossTrackModel = CrossTrackModel::ReferenceLine;
    custom.pushSteeringLimit = 0.15;
    custom.avoidObstacles = false;
    custom.timingOffset = 1.5;
    expectSame(parseMPCParameters(mpcParametersToYaml(custom), "round-trip"), custom);

    const MPCParameters partial = parseMPCParameters("collision_weight: 0\n", "x");
    EXPECT_EQ(partial.collisionWeight, 0.0);
    EXPECT_EQ(partial.crossTrackWeight, MPCParameters{}.crossTrackWeight);
    expectSame(parseMPCParameters("", "empty"), MPCParameters{});
}

TEST_F(MPCParametersYamlTest, RejectsBadInputNamingTheKey)
{
    EXPECT_EQ(rejectedKey("cross_track_wieght: 100\n"), "cross_track_wieght");  // typo
    EXPECT_EQ(rejectedKey("timing_weight: .nan\n"), "timing_weight");
    EXPECT_EQ(rejectedKey("speed: .inf\n"), "speed");
    EXPECT_EQ(rejectedKey("speed: fast\n"), "speed");
    EXPECT_EQ(rejectedKey("rollout_count: 2.5\n"), "rollout_count");
    EXPECT_EQ(rejectedKey("rollout_count: -3\n"), "rollout_count");
    EXPECT_EQ(rejectedKey("steering_levels: 8\n"), "steering_levels");          // validated: must be odd
    EXPECT_EQ(rejectedKey("push_steering_limit: 2\n"), "push_steering_limit");  // beyond pi/2
    EXPECT_EQ(rejectedKey("cross_track_model: sideways\n"), "cross_track_model");
    // The car's geometry is the scenario's physics, not an MPC parameter.
    EXPECT_EQ(rejectedKey("footprint: {front: 0.4, back: 0.1, half_width: 0.175}\n"), "footprint");
    EXPECT_EQ(rejectedKey("wheelbase: 0.29\n"), "wheelbase");
    EXPECT_EQ(rejectedKey("avoid_obstacles: maybe\n"), "avoid_obstacles");
    EXPECT_EQ(rejectedKey("[1, 2]\n"), "");
    EXPECT_EQ(rejectedKey("speed: [0.4\n"), "");  // not YAML
    EXPECT_THROW(loadMPCParameters("/nonexistent/mpc.yaml"), InputError);
}
