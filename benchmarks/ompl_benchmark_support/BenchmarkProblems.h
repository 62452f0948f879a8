#ifndef OMPL_PUSHR_BENCHMARKS_OMPL_BENCHMARK_SUPPORT_BENCHMARK_PROBLEMS_H
#define OMPL_PUSHR_BENCHMARKS_OMPL_BENCHMARK_SUPPORT_BENCHMARK_PROBLEMS_H

// The planning problems of benchmarks/single_robot_push and benchmarks/multi_robot: the approach and push
// phases of the bundled PuSHR scenarios (as the PuSHR pipeline poses them) and CL-CBS benchmark instances.
#include <optional>
#include <string>
#include <vector>

#include "ompl_pushr/multirobot/CLCBSParameters.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr::benchmark
{
    /** One benchmark problem: a multi-robot problem (one robot for the single-robot benchmark) and where it
        comes from. */
    struct BenchmarkProblem
    {
        /** "ex1_round1_approach", "ex1_round1_push_car2", "map50by50_agents10_empty_ex0", ... */
        std::string name;
        /** The scenario or instance file it was derived from. */
        std::string source;
        /** "approach", "push" or "clcbs-instance". */
        std::string phase;
        MultiRobotProblem problem;
        /** Per robot, the block it carries in this problem (a push), as a box at its pose at the start. */
        std::vector<std::optional<OrientedBox>> carried;
        /** The CL-CBS parameters the problem is meant for: the PuSHR pipeline's profile of the phase, or
            the original benchmark's. */
        CLCBSParameters search;
    };

    /** Whether robot \e robot's goal differs from its start (beyond the goal tolerances). */
    bool robotMoves(const MultiRobotProblem &problem, std::size_t robot);

    /** The approach and push phases of \e scenario, one joint problem per CL-CBS segment of the plan
        PushrPlanner makes for it (default parameters): every robot (idle ones stay put), the phase's
        profiles (steering limit, reverse, the carried block in the footprint), the static obstacles and the
        blocks that are not carried as box obstacles, and the segment's starts and pre-goals. A segment that
        was planned as a straight line is left out (no search problem); so are the segments after a
        failure, which PushrPlanner does not reach. Throws ompl::Exception if the plan has no segment. */
    std::vector<BenchmarkProblem> scenarioPhaseProblems(const Scenario &scenario);

    /** The single-robot problems of a joint problem: one per robot that moves, alone with the blocks it does
        not carry as box obstacles (those the others carry at their poses at the start) and the robots that
        stay put; the robots that move are left out. */
    std::vector<BenchmarkProblem> singleRobotProblems(const BenchmarkProblem &joint);

    /** The CL-CBS instances below \e folder whose path relative to it matches the regular expression
        \e filter (searched), sorted by path, with the original benchmark's parameters. Throws
        ompl_pushr::InputError for an unreadable instance. */
    std::vector<BenchmarkProblem> clcbsInstanceProblems(const std::string &folder, const std::string &filter);
}  // namespace ompl_pushr::benchmark

#endif
