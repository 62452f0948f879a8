#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "ompl_pushr/validity/FclCollisionBackend.h"
#include "ompl_pushr/validity/SatCollisionBackend.h"

// Counts every heap allocation of this test executable, to pin "no allocation per query".
namespace
{
    std::atomic<std::size_t> allocations{0};
}

void *operator new(std::size_t size)
{
    ++allocations;
    if (void *memory = std::malloc(size == 0 ? 1 : size))
        return memory;
    throw std::bad_alloc();
}

void operator delete(void *memory) noexcept
{
    std::free(memory);
}

void operator delete(void *memory, std::size_t) noexcept
{
    std::free(memory);
}

using namespace ompl_pushr;

TEST(CollisionQueries, DoNotAllocate)
{
    std::mt19937 rng(8);
    Environment environment;
    std::uniform_real_distribution<double> x(0.0, 4.0), y(0.0, 6.0), yaw(-M_PI, M_PI);
    for (int i = 0; i < 20; ++i)
    {
        environment.boxObstacles.push_back({x(rng), y(rng), yaw(rng), 0.05, 0.1});
        environment.circleObstacles.push_back({x(rng), y(rng), 0.1});
    }
    std::vector<Pose2> poses(5000);
    for (Pose2 &pose : poses)
        pose = {x(rng), y(rng), yaw(rng)};
    const SatCollisionBackend sat(environment);
    const FclCollisionBackend fcl(environment);
    const Footprint car = Footprint::mushrCar();
    const Footprint carrying = Footprint::mushrCarrying();

    // Warm-up: FCL's per-thread car prism and contact buffer are built on first use.
    std::size_t hits = fcl.collides(car, poses[0]) + fcl.collides(carrying, poses[1]);
    for (const Pose2 &pose : poses)
        hits += fcl.collides(car, pose);

    std::size_t before = allocations.load();
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
        const Footprint &footprint = i % 2 ? car : carrying;
        hits += sat.collides(footprint, poses[i]);
        hits += sat.clearance(footprint, poses[i]) > 0.0;
        hits += footprintCollides(footprint, poses[i], environment);
        hits += footprintsOverlap(car, poses[i], carrying, poses[(i + 1) % poses.size()]);
    }
    EXPECT_EQ(allocations.load() - before, 0u) << "2-D backend";

    // Our FCL layer allocates nothing per query (the car prism and contact buffer are per thread), as the
    // collision-free queries show. On a box-box contact FCL 0.7's own boxBoxIntersect() fills a local
    // std::vector of contact points, whatever the request asks: reported, not asserted.
    std::size_t freeQueries = 0, contacts = 0, allocationsOnContact = 0;
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
        const Footprint &footprint = i % 2 ? car : carrying;
        const bool expected = sat.collides(footprint, poses[i]);
        before = allocations.load();
        const bool hit = fcl.collides(footprint, poses[i]);
        const std::size_t allocated = allocations.load() - before;
        ASSERT_EQ(hit, expected);
        if (hit)
        {
            ++contacts;
            allocationsOnContact += allocated;
        }
        else
        {
            ++freeQueries;
            ASSERT_EQ(allocated, 0u) << "collision-free FCL query " << i;
        }
    }
    EXPECT_GT(freeQueries, 1000u);
    EXPECT_GT(contacts, 100u);
    EXPECT_GT(hits, 1000u);
    RecordProperty("fcl_allocations_per_contact", static_cast<int>(allocationsOnContact / contacts));

    // FCL's GJK distance builds libccd shapes on the heap per call: reported, not under our control.
    before = allocations.load();
    for (std::size_t i = 0; i < 100; ++i)
        fcl.clearance(car, poses[i]);
    RecordProperty("fcl_clearance_allocations_per_query", static_cast<int>((allocations.load() - before) / 100));
}
