// Time of one TrackingMPC::computeControl() for one robot with three others around, the per-cycle cost
// of PuSHR's decentralised controller (target: under 1 ms; the original ran at up to 50 Hz in Python).
//
// The robot tracks a plan with straights, free arcs, a wait, a reverse stretch and a push, closed in a
// loop with the exact kinematic car at 20 Hz so that every call sees a fresh state; three other robots
// drive around it. Prints the median, p99, mean and max over all calls.
//
// Usage: benchmark_mpc_step [calls]   (default 20000)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <vector>

#include <ompl/util/Console.h>

#include "ompl_pushr/control/TrackingMPC.h"

using namespace ompl_pushr;

namespace
{
    /** A CL-CBS-like plan: one point per 0.5 s step at 0.4 m/s. */
    Trajectory makeBenchmarkPlan()
    {
        struct Step
        {
            Direction direction;
            double steering;
            Phase phase;
            unsigned count;
        };
        const std::vector<Step> steps{
            {Direction::Forward, 0.0, Phase::Approach, 4},  {Direction::Forward, 0.314, Phase::Approach, 5},
            {Direction::Stopped, 0.0, Phase::Wait, 3},      {Direction::Forward, -0.314, Phase::Approach, 4},
            {Direction::Forward, 0.0, Phase::Push, 3},      {Direction::Forward, 0.17, Phase::Push, 5},
            {Direction::Reverse, 0.314, Phase::BackOff, 4}, {Direction::Forward, 0.0, Phase::Approach, 4}};
        Trajectory plan;
        Pose2 pose{0.6, 0.6, 0.0};
        double time = 0.0;
        for (const Step &step : steps)
            for (unsigned i = 0; i < step.count; ++i)
            {
                plan.push_back({time, pose, step.direction, step.phase});
                if (step.direction != Direction::Stopped)
                    pose = integrateControl(
                        pose,
                        {step.direction == Direction::Reverse ? -kPaperSpeedLimit : kPaperSpeedLimit, step.steering},
                        0.5, kMushrWheelbase);
                time += 0.5;
            }
        plan.push_back({time, pose, Direction::Stopped, Phase::Wait});
        return plan;
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const long calls = argc > 1 ? std::max(1L, std::atol(argv[1])) : 20000L;

    Environment environment;  // the 4 x 6 m workspace, footprint inside with a 0.5 m margin
    const MPCParameters parameters;
    TrackingMPC mpc(parameters, environment);
    const Trajectory plan = makeBenchmarkPlan();

    std::vector<double> microseconds;
    microseconds.reserve(static_cast<std::size_t>(calls));
    std::vector<OtherRobotState> others(3);
    Pose2 pose;
    double time = 0.0;
    bool restart = true;
    for (long call = 0; call < calls; ++call)
    {
        if (restart)
        {
            mpc.setPlan(plan);
            pose = {plan.front().pose.x + 0.03, plan.front().pose.y - 0.02, plan.front().pose.yaw + 0.03};
            time = 0.0;
            restart = false;
        }
        // Three robots circling the workspace centre at different radii, close enough to count.
        for (std::size_t o = 0; o < others.size(); ++o)
        {
            const double phase = 0.3 * time + 2.1 * static_cast<double>(o);
            const double radius = 0.6 + 0.4 * static_cast<double>(o);
            others[o].pose = {2.0 + radius * std::cos(phase), 3.0 + radius * std::sin(phase), phase + M_PI / 2};
            others[o].speed = 0.3 * radius;
        }
        const auto start = std::chrono::steady_clock::now();
        const CarControl control = mpc.computeControl(pose, time, others);
        const auto stop = std::chrono::steady_clock::now();
        microseconds.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
        pose = integrateControl(pose, control, 0.05, parameters.physics.car.wheelbase);
        time += 0.05;
        restart = mpc.isFinished() || time > plan.back().time + 10.0;
    }

    std::vector<double> sorted = microseconds;
    std::sort(sorted.begin(), sorted.end());
    auto quantile = [&](double q)
    { return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * static_cast<double>(sorted.size())))]; };
    const double mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
    std::printf("TrackingMPC::computeControl, 1 robot + 3 others, K = %u rollouts x N = %u steps\n",
                parameters.rolloutCount, parameters.horizonSteps);
    std::printf("calls: %ld\n", calls);
    std::printf("median: %.1f us\n", quantile(0.5));
    std::printf("p99:    %.1f us\n", quantile(0.99));
    std::printf("mean:   %.1f us\n", mean);
    std::printf("p99.9:  %.1f us\n", quantile(0.999));
    std::printf("max:    %.1f us (call %ld; on a shared machine the tail is mostly preemption)\n", sorted.back(),
                static_cast<long>(std::max_element(microseconds.begin(), microseconds.end()) - microseconds.begin()));
    std::printf("target: < 1000 us per call -> %s\n", quantile(0.99) < 1000.0 ? "met" : "NOT met");
    return 0;
}
