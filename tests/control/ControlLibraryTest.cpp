#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include <ompl/util/Console.h>

#include "ompl_pushr/control/ControlLibrary.h"
#include "ompl_pushr/control/TrackingMPC.h"

using namespace ompl_pushr;

namespace
{
    ControlLibrary::Parameters paperLibrary(double limit = 0.38)
    {
        ControlLibrary::Parameters parameters;
        parameters.steeringLimit = limit;
        return parameters;
    }

    /** Least pairwise Hausdorff distance among the moving sequences: what the selection maximises. */
    double dispersion(const ControlLibrary &library)
    {
        double least = INFINITY;
        for (std::size_t a = 1; a < library.size(); ++a)
            for (std::size_t b = a + 1; b < library.size(); ++b)
                least = std::min(least, library.hausdorffDistance(a, b));
        return least;
    }
}  // namespace

class ControlLibraryTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(ControlLibraryTest, IsDeterministic)
{
    const ControlLibrary first(paperLibrary());
    const ControlLibrary second(paperLibrary());
    ASSERT_EQ(first.size(), second.size());
    for (std::size_t k = 0; k < first.size(); ++k)
        for (unsigned j = 0; j < first.horizonSteps(); ++j)
        {
            EXPECT_EQ(first.steering(k, j), second.steering(k, j));
            EXPECT_EQ(first.rolloutPose(k, j).x, second.rolloutPose(k, j).x);
            EXPECT_EQ(first.rolloutPose(k, j).y, second.rolloutPose(k, j).y);
        }
}

TEST_F(ControlLibraryTest, HoldsStopStraightAndDistinctSequencesWithinLimits)
{
    for (double limit : {0.38, 0.17})
    {
        const ControlLibrary library(paperLibrary(limit));
        ASSERT_EQ(library.size(), 30u);
        EXPECT_TRUE(library.isStop(ControlLibrary::stopIndex()));
        EXPECT_EQ(library.control(ControlLibrary::stopIndex(), 0).speed, 0.0);
        EXPECT_FALSE(library.isStop(ControlLibrary::straightIndex()));
        std::set<std::vector<double>> distinct;
        for (std::size_t k = 0; k < library.size(); ++k)
        {
            std::vector<double> steering;
            for (unsigned j = 0; j < library.horizonSteps(); ++j)
            {
                steering.push_back(library.steering(k, j));
                EXPECT_LE(std::fabs(library.steering(k, j)), limit + 1e-12);
                if (k == ControlLibrary::straightIndex() || k == ControlLibrary::stopIndex())
                    EXPECT_EQ(library.steering(k, j), 0.0);
                // Three constant blocks of four steps.
                if (j % 4 != 0)
                    EXPECT_EQ(library.steering(k, j), library.steering(k, j - 1));
            }
            if (k != ControlLibrary::stopIndex())
                EXPECT_TRUE(distinct.insert(steering).second) << "sequence " << k << " repeats another";
            EXPECT_EQ(library.isStop(k), k == ControlLibrary::stopIndex());
        }
        // The straight rollout covers v N dt = 0.6 m; the stop stays at the origin.
        EXPECT_NEAR(library.rolloutPose(ControlLibrary::straightIndex(), 11).x, 0.6, 1e-12);
        EXPECT_EQ(library.rolloutPose(ControlLibrary::stopIndex(), 11).x, 0.0);
        // The extremes of the steering range are used (farthest-point selection reaches them first).
        bool fullLeft = false, fullRight = false;
        for (std::size_t k = 0; k < library.size(); ++k)
        {
            fullLeft = fullLeft || library.steering(k, 0) == limit;
            fullRight = fullRight || library.steering(k, 0) == -limit;
        }
        EXPECT_TRUE(fullLeft);
        EXPECT_TRUE(fullRight);
    }
}

TEST_F(ControlLibraryTest, IsAFarthestPointTraversal)
{
    // Each chosen sequence was the one farthest from those before it, so its distance to them can only
    // shrink along the library; and the 29 moving sequences stay well apart.
    const ControlLibrary library(paperLibrary());
    double previous = INFINITY;
    for (std::size_t k = ControlLibrary::straightIndex() + 1; k < library.size(); ++k)
    {
        double toEarlier = INFINITY;
        for (std::size_t i = ControlLibrary::straightIndex(); i < k; ++i)
            toEarlier = std::min(toEarlier, library.hausdorffDistance(k, i));
        EXPECT_LE(toEarlier, previous + 1e-12) << "sequence " << k;
        previous = toEarlier;
    }
    EXPECT_GT(dispersion(library), 0.02);
    // A longer library starts with the same sequences.
    ControlLibrary::Parameters longer = paperLibrary();
    longer.size = 60;
    const ControlLibrary extended(longer);
    for (std::size_t k = 0; k < library.size(); ++k)
        for (unsigned j = 0; j < library.horizonSteps(); ++j)
            EXPECT_EQ(library.steering(k, j), extended.steering(k, j));
}

TEST_F(ControlLibraryTest, TrackingMPCBuildsOneLibraryPerPhase)
{
    const MPCParameters parameters;
    const TrackingMPC mpc(parameters);
    EXPECT_EQ(mpc.getLibrary(false).getParameters().steeringLimit, parameters.freeSteeringLimit);
    // The push library never steers beyond the physics' stable-pushing limit (0.17 rad, below the servo's 0.38).
    EXPECT_EQ(mpc.getLibrary(true).getParameters().steeringLimit, parameters.pushSteering());
    EXPECT_NEAR(parameters.pushSteering(), 0.17, 1e-12);
    // Shared libraries must match the parameters.
    auto wrong = TrackingMPC::makeLibrary(parameters, true);
    EXPECT_THROW(TrackingMPC(parameters, {}, wrong, wrong), std::invalid_argument);
    EXPECT_NO_THROW(TrackingMPC(parameters, {}, TrackingMPC::makeLibrary(parameters, false), wrong));
}

TEST_F(ControlLibraryTest, RejectsUnusableParameters)
{
    ControlLibrary::Parameters even = paperLibrary();
    even.steeringLevels = 4;
    EXPECT_THROW(ControlLibrary{even}, std::invalid_argument);
    ControlLibrary::Parameters tooMany = paperLibrary();
    tooMany.size = 9 * 9 * 9 + 2;
    EXPECT_THROW(ControlLibrary{tooMany}, std::invalid_argument);
    ControlLibrary::Parameters nan = paperLibrary();
    nan.stepDuration = NAN;
    EXPECT_THROW(ControlLibrary{nan}, std::invalid_argument);
}
