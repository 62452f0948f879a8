// shortestDubinsCurve() against OMPL's Dubins solver where OMPL is sound, and on the pairs where OMPL 1.5.2
// aborts the process (an assertion Debian keeps).
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include "ompl_pushr/state_spaces/DubinsCurve.h"
#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"
#include "support/DubinsAbortPairs.h"

namespace ob = ompl::base;
using ompl_pushr::DubinsCurve;
using ompl_pushr::Pose2;

namespace
{
    /** Position error (in radii) plus heading error of where \e curve ends. */
    double endError(const Pose2 &from, const Pose2 &to, const DubinsCurve &curve, double radius)
    {
        const Pose2 end = ompl_pushr::endOfDubinsCurve(from, curve, radius);
        return std::hypot(end.x - to.x, end.y - to.y) / radius +
               std::fabs(ompl_pushr::angleDifference(end.yaw, to.yaw));
    }

    /** Whether OMPL computes this pair without snapping: every arc of every word at least 1e-5 rad from a
        whole turn, the inner-tangent and three-arc circles at least 1e-5 radii from touching, the poses
        apart (the circle centres are computed here, independently of the solver). */
    bool nonDegenerate(const Pose2 &a, const Pose2 &b, double radius)
    {
        const double margin = 1e-5;
        const double dx = (b.x - a.x) / radius, dy = (b.y - a.y) / radius;
        if (std::hypot(dx, dy) < margin)
            return false;
        const double l1x = -std::sin(a.yaw), l1y = std::cos(a.yaw);
        const double l2x = dx - std::sin(b.yaw), l2y = dy + std::cos(b.yaw);
        const double lsr = std::hypot(dx + std::sin(b.yaw) - l1x, dy - std::cos(b.yaw) - l1y);
        const double rsl = std::hypot(l2x + l1x, l2y + l1y);
        const double lrl = std::hypot(l2x - l1x, l2y - l1y);
        const double rlr = std::hypot(dx + std::sin(b.yaw) + l1x, dy - std::cos(b.yaw) + l1y);
        for (const double inner : {lsr, rsl})
            if (std::fabs(inner - 2.0) < margin)
                return false;
        for (const double outer : {lrl, rlr})
            if (std::fabs(outer - 4.0) < margin)
                return false;
        for (const DubinsCurve &curve : ompl_pushr::dubinsCurves(a, b, radius))
            for (int i = 0; i < 3; i += 2)
                if (curve.lengths[i] < margin || curve.lengths[i] > 2.0 * M_PI - margin)
                    return false;
        return true;
    }

    void setState(ob::State *state, const Pose2 &pose)
    {
        auto *se2 = state->as<ob::SE2StateSpace::StateType>();
        se2->setXY(pose.x, pose.y);
        se2->setYaw(pose.yaw);
    }
}  // namespace

TEST(DubinsCurve, AgreesWithOmplWhereOmplDoesNotSnap)
{
    std::mt19937_64 rng(20261217);
    std::uniform_real_distribution<double> position(-8.0, 8.0), yaw(-M_PI, M_PI);
    std::size_t compared = 0;
    for (const double radius : {0.5, 1.0, 1.92})
    {
        const auto ompl = std::make_shared<ob::DubinsStateSpace>(radius, false);
        ob::ScopedState<> a(ompl), b(ompl);
        for (int i = 0; i < 100000; ++i)
        {
            const Pose2 from{position(rng), position(rng), yaw(rng)}, to{position(rng), position(rng), yaw(rng)};
            if (!nonDegenerate(from, to, radius))
                continue;
            setState(a.get(), from);
            setState(b.get(), to);
            const ob::DubinsStateSpace::DubinsPath reference = ompl->dubins(a.get(), b.get());
            const DubinsCurve curve = ompl_pushr::shortestDubinsCurve(from, to, radius);
            ASSERT_NEAR(curve.length(), reference.length(), 1e-9 * (1.0 + reference.length()));
            if (reference.type_ == ob::DubinsStateSpace::dubinsPathType[static_cast<int>(curve.word)])
                for (int k = 0; k < 3; ++k)
                    ASSERT_NEAR(curve.lengths[k], reference.length_[k], 1e-9 * (1.0 + reference.length()));
            ASSERT_LT(endError(from, to, curve, radius), 1e-8 * (1.0 + curve.length()));
            ++compared;
        }
    }
    EXPECT_GT(compared, 290000u);
}

TEST(DubinsCurve, EndsAtTheGoalOnNearDegeneratePairs)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double radius = 1.0;
    for (int i = 0; i < 200000; ++i)
    {
        const Pose2 from{5.0 * unit(rng), 5.0 * unit(rng), M_PI * unit(rng)};
        const double tiny = std::pow(10.0, -4.0 - 12.0 * std::fabs(unit(rng)));
        Pose2 to;
        switch (i % 4)
        {
            case 0:  // almost straight ahead, almost the same heading (where OMPL aborts)
            {
                const double ahead = std::pow(10.0, 3.0 * std::fabs(unit(rng)));
                to = {from.x + ahead * std::cos(from.yaw) + tiny * unit(rng),
                      from.y + ahead * std::sin(from.yaw) + tiny * unit(rng), from.yaw + tiny * unit(rng)};
                break;
            }
            case 1:  // almost the same pose
                to = {from.x + tiny * unit(rng), from.y + tiny * unit(rng), from.yaw + tiny * unit(rng)};
                break;
            case 2:  // turning circles almost touching (inner tangents and three-arc words appear or vanish)
            {
                const double yaw = M_PI * unit(rng);
                const double gap = (i % 8 < 4 ? 2.0 : 4.0) + tiny * unit(rng);
                const double angle = M_PI * unit(rng);
                // Left circle of `from` at c1; the goal's right (or left) circle at c1 + gap * (cos, sin).
                const double c1x = from.x - std::sin(from.yaw), c1y = from.y + std::cos(from.yaw);
                const double c2x = c1x + gap * std::cos(angle), c2y = c1y + gap * std::sin(angle);
                to = i % 8 < 4 ? Pose2{c2x - std::sin(yaw), c2y + std::cos(yaw), yaw}
                               : Pose2{c2x + std::sin(yaw), c2y - std::cos(yaw), yaw};
                break;
            }
            default:  // huge distances relative to the radius
            {
                const double far = std::pow(10.0, 6.0 * std::fabs(unit(rng)));
                to = {from.x + far * unit(rng), from.y + far * unit(rng), M_PI * unit(rng)};
            }
        }
        to.yaw = ompl_pushr::normalizeAngle(to.yaw);
        const DubinsCurve curve = ompl_pushr::shortestDubinsCurve(from, to, radius);
        ASSERT_TRUE(std::isfinite(curve.length()));
        // OMPL's convention: poses within 1e-6 of each other are joined by a straight of their distance.
        if (std::hypot(to.x - from.x, to.y - from.y) < 1e-6 &&
            std::fabs(ompl_pushr::angleDifference(to.yaw, from.yaw)) < 1e-6)
            continue;
        ASSERT_LT(endError(from, to, curve, radius), 1e-8 * (1.0 + curve.length()))
            << "pair " << i << ": from " << from.x << " " << from.y << " " << from.yaw;
    }
}

TEST(DubinsCurve, PairsOnWhichOmplAbortsGiveTheStraightAhead)
{
    // OMPL 1.5.2 aborts on each (tests/support/DubinsAbortPairs.h says where and why).
    const auto &pairs = ompl_pushr::test::dubinsAbortPairs();
    auto space = std::make_shared<ompl_pushr::PushReedsSheppStateSpace>(
        ompl_pushr::PushReedsSheppStateSpace::Parameters{}, ompl_pushr::PushReedsSheppStateSpace::Mode::Pushing);
    ob::ScopedState<> a(space), b(space);
    for (const auto &pair : pairs)
    {
        const DubinsCurve curve = ompl_pushr::shortestDubinsCurve(pair[0], pair[1], 1.0);
        EXPECT_LT(endError(pair[0], pair[1], curve, 1.0), 1e-8 * (1.0 + curve.length()));
        // Nearly straight ahead: the shortest forward curve is barely longer than the gap.
        const double gap = std::hypot(pair[1].x - pair[0].x, pair[1].y - pair[0].y);
        EXPECT_NEAR(curve.length(), gap, 1e-3);
        // The space built on it answers too (the radius scales the pair, not the outcome).
        ompl_pushr::PushReedsSheppStateSpace::setPose(a.get(), pair[0]);
        ompl_pushr::PushReedsSheppStateSpace::setPose(b.get(), pair[1]);
        EXPECT_TRUE(std::isfinite(space->distance(a.get(), b.get())));
    }
}
