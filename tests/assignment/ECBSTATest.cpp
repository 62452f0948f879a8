#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <random>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "AssignmentTestSupport.h"
#include "ompl_pushr/assignment/ECBSTA.h"
#include "ompl_pushr/assignment/GridDistanceCache.h"
#include "ompl_pushr/io/EcbsTaFormat.h"
#include "support/TestData.h"

using namespace ompl_pushr;
using ompl_pushr::test::bruteForceOptimum;
using ompl_pushr::test::checkSolution;
using ompl_pushr::test::kInfeasible;
using ompl_pushr::test::randomProblem;

namespace
{
    class ECBSTATest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    TaskAssignmentSolution solve(const TaskAssignmentProblem &problem, double w, double seconds = 10.0)
    {
        ECBSTA solver(problem);
        solver.setSuboptimality(w);
        return solver.solve(ompl::base::timedPlannerTerminationCondition(seconds));
    }

    std::string describe(const std::vector<std::string> &problems)
    {
        std::string text;
        for (const auto &problem : problems)
            text += "\n  " + problem;
        return text;
    }

    /** Sum of shortest-path costs of the cheapest assignment: what no solution can beat. */
    long cheapestAssignment(const TaskAssignmentProblem &problem)
    {
        const GridDistanceCache distances(problem.grid);
        long best = kInfeasible;
        for (const auto &assignment : test::allAssignments(problem))
        {
            long cost = 0;
            for (std::size_t i = 0; i < assignment.size() && cost != kInfeasible; ++i)
            {
                if (assignment[i] < 0)
                    continue;
                int from = problem.grid->indexOf(problem.starts[i]);
                for (const GridCell &cell : problem.tasks[static_cast<std::size_t>(assignment[i])])
                {
                    const int leg = distances.distance(from, problem.grid->indexOf(cell));
                    if (leg == GridDistanceCache::kUnreachable)
                    {
                        cost = kInfeasible;
                        break;
                    }
                    cost += leg;
                    from = problem.grid->indexOf(cell);
                }
            }
            best = std::min(best, cost);
        }
        return best;
    }
}  // namespace

TEST_F(ECBSTATest, OptimalWithWeightOneOnRandomTinyInstances)
{
    // Both objectives, with and without blocks, n > m, n = m and n < m; the reference is a joint
    // Dijkstra over every assignment.
    std::mt19937 rng(20240611);
    int solvedCount = 0;
    int infeasibleCount = 0;
    int interactingCount = 0;  // instances where the robots get in each other's way
    for (int trial = 0; trial < 80; ++trial)
    {
        // Cramped grids (3 x 2 to 4 x 3) so that the robots interact; every fifth with three robots.
        const bool three = trial % 5 == 4;
        const int width = 3 + static_cast<int>(rng() % 2);
        const int height = three ? 3 : 2 + static_cast<int>(rng() % 2);
        const std::size_t robots = three ? 3 : 2;
        const std::size_t tasks = three ? 2 + rng() % 2 : 1 + rng() % 3;
        TaskAssignmentProblem problem = randomProblem(rng, width, height, robots, tasks, static_cast<int>(rng() % 2),
                                                      three ? 1 + static_cast<int>(rng() % 2) : 2);
        problem.goalWaitsFree = trial % 2 == 1;
        const long optimum = bruteForceOptimum(problem);
        const TaskAssignmentSolution solution = solve(problem, 1.0, 2.0);
        SCOPED_TRACE("trial " + std::to_string(trial));
        if (optimum == kInfeasible)
        {
            ++infeasibleCount;
            EXPECT_NE(solution.status, PlanningStatus::Solved);
            continue;
        }
        ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
        ++solvedCount;
        if (optimum > cheapestAssignment(problem))
            ++interactingCount;
        EXPECT_EQ(solution.cost, optimum);
        EXPECT_LE(solution.lowerBound, optimum);
        EXPECT_GE(solution.cost, cheapestAssignment(problem));
        const auto problems = checkSolution(problem, solution);
        EXPECT_TRUE(problems.empty()) << describe(problems);
    }
    // The sample must exercise the solver: mostly solvable, often with robots in each other's way,
    // sometimes impossible.
    EXPECT_GT(solvedCount, 50);
    EXPECT_GT(interactingCount, 15);
    std::cout << solvedCount << " solved (" << interactingCount << " with interaction), " << infeasibleCount
              << " infeasible\n";
}

TEST_F(ECBSTATest, WithinWeightOfTheOptimum)
{
    std::mt19937 rng(99);
    for (int trial = 0; trial < 30; ++trial)
    {
        TaskAssignmentProblem problem =
            randomProblem(rng, 4, 3, 2 + rng() % 2 == 0 ? 2 : 3, 2, static_cast<int>(rng() % 2), 1 + rng() % 2);
        problem.goalWaitsFree = trial % 3 == 0;
        if (problem.robotCount() == 3)
            problem.tasks.resize(2);
        const long optimum = bruteForceOptimum(problem);
        if (optimum == kInfeasible)
            continue;
        for (double w : {1.2, 1.5, 2.0})
        {
            const TaskAssignmentSolution solution = solve(problem, w, 5.0);
            SCOPED_TRACE("trial " + std::to_string(trial) + " w " + std::to_string(w));
            ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
            EXPECT_LE(static_cast<double>(solution.cost), w * static_cast<double>(optimum) + 1e-9);
            EXPECT_LE(static_cast<double>(solution.cost), w * static_cast<double>(solution.lowerBound) + 1e-9);
            EXPECT_LE(solution.lowerBound, optimum);
            EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));
        }
    }
}

TEST_F(ECBSTATest, ConflictFreeOnCrowdedGridsWithBlocks)
{
    // Larger than the brute force can handle: check validity and the bound only.
    std::mt19937 rng(5);
    for (int trial = 0; trial < 12; ++trial)
    {
        const std::size_t robots = 4 + rng() % 5;
        const std::size_t tasks = 3 + rng() % 6;
        TaskAssignmentProblem problem = randomProblem(rng, 7, 6, robots, tasks, 6, 2);
        problem.goalWaitsFree = trial % 2 == 0;
        const TaskAssignmentSolution solution = solve(problem, 1.3, 10.0);
        SCOPED_TRACE("trial " + std::to_string(trial));
        if (solution.status != PlanningStatus::Solved)
        {
            EXPECT_NE(solution.message, "");
            continue;
        }
        EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));
        EXPECT_LE(static_cast<double>(solution.cost), 1.3 * static_cast<double>(solution.lowerBound) + 1e-9);
        EXPECT_GE(solution.lowerBound, cheapestAssignment(problem));
        EXPECT_EQ(solution.assignmentCost <= solution.cost, true);
    }
}

TEST_F(ECBSTATest, KeepsOthersOutOfABlockCellUntilItIsCollected)
{
    // A corridor along y = 0 with niches at x = 0, 2, 4, 5. Robot 1 would cross robot 0's block at
    // (3, 0) at t = 1, three steps before robot 0 can collect it: the block rule makes it wait in the
    // niche at (2, 1) and let robot 0 pass.
    auto grid = std::make_shared<GridMap>(6, 2);
    grid->setBlocked({1, 1});
    grid->setBlocked({3, 1});
    TaskAssignmentProblem problem;
    problem.grid = grid;
    problem.starts = {{0, 1}, {2, 0}};
    problem.tasks = {{{3, 0}, {4, 1}}, {{5, 0}}};
    problem.eligible = {{true, false}, {false, true}};
    const TaskAssignmentSolution solution = solve(problem, 1.0);
    ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
    EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));
    EXPECT_EQ(solution.cost, bruteForceOptimum(problem));

    // Without the rule robot 1 just goes ahead: 3 + 6 steps.
    problem.pickupBlocksCell = false;
    const TaskAssignmentSolution unblocked = solve(problem, 1.0);
    ASSERT_EQ(unblocked.status, PlanningStatus::Solved);
    EXPECT_EQ(unblocked.cost, 9);
    EXPECT_EQ(unblocked.cost, bruteForceOptimum(problem));
    EXPECT_GT(solution.cost, unblocked.cost);
}

TEST_F(ECBSTATest, IdleRobotMakesWayAndCostsItsLastMove)
{
    // Robot 1 has no task (two robots, one task) but sits in the only corridor robot 0 must take.
    auto grid = std::make_shared<GridMap>(5, 2);
    for (int x : {0, 1, 3, 4})
        grid->setBlocked({x, 1});
    TaskAssignmentProblem problem;
    problem.grid = grid;
    problem.starts = {{0, 0}, {2, 0}};
    problem.tasks = {{{4, 0}}};
    problem.eligible = {{true}, {false}};
    const TaskAssignmentSolution solution = solve(problem, 1.0);
    ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
    EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));
    EXPECT_EQ(solution.taskOfRobot, (std::vector<int>{0, -1}));
    // Robot 1 steps into the niche (2, 1) at t = 1 and may stay there: cost 1; robot 0 needs 4 steps.
    EXPECT_EQ(solution.pathCosts[1], 1);
    EXPECT_EQ(solution.pathCosts[0], 4);
}

TEST_F(ECBSTATest, ObviouslyInfeasibleProblemsFailAtOnce)
{
    auto grid = std::make_shared<GridMap>(4, 4);
    grid->setBlocked({3, 3});
    TaskAssignmentProblem base;
    base.grid = grid;
    base.starts = {{0, 0}, {1, 0}};
    base.tasks = {{{2, 2}}, {{3, 0}}};

    const auto expectInfeasible = [](const TaskAssignmentProblem &problem, const std::string &what)
    {
        const auto started = std::chrono::steady_clock::now();
        const TaskAssignmentSolution solution = solve(problem, 1.3, 20.0);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        EXPECT_EQ(solution.status, PlanningStatus::Infeasible) << what;
        EXPECT_LT(seconds, 1.0) << what;  // detected before any search, not by running out of time
        EXPECT_FALSE(solution.message.empty()) << what;
    };
    TaskAssignmentProblem blockedTask = base;
    blockedTask.tasks[0] = {{3, 3}};
    expectInfeasible(blockedTask, "task on a blocked cell");
    TaskAssignmentProblem outside = base;
    outside.tasks[1] = {{4, 0}};
    expectInfeasible(outside, "task outside the grid");
    TaskAssignmentProblem sameStart = base;
    sameStart.starts[1] = {0, 0};
    expectInfeasible(sameStart, "two robots in one cell");
    TaskAssignmentProblem sameGoal = base;
    sameGoal.tasks[1] = {{2, 2}};
    expectInfeasible(sameGoal, "two tasks ending in one cell");
    TaskAssignmentProblem walledIn = base;
    walledIn.grid = std::make_shared<GridMap>(*grid);
    auto wall = std::make_shared<GridMap>(*grid);
    for (int y = 0; y < 4; ++y)
        wall->setBlocked({2, y});
    walledIn.grid = wall;
    walledIn.tasks = {{{3, 1}}, {{3, 0}}};
    expectInfeasible(walledIn, "tasks nobody can reach");
    TaskAssignmentProblem noRobots = base;
    noRobots.starts.clear();
    expectInfeasible(noRobots, "no robots");
}

TEST_F(ECBSTATest, UnsolvableSwapEndsInTimeWithoutHanging)
{
    // Two robots must swap ends of a dead-end corridor: impossible, but only the search can tell.
    auto grid = std::make_shared<GridMap>(4, 1);
    TaskAssignmentProblem problem;
    problem.grid = grid;
    problem.starts = {{0, 0}, {3, 0}};
    problem.tasks = {{{3, 0}}, {{0, 0}}};
    problem.eligible = {{true, false}, {false, true}};
    const auto started = std::chrono::steady_clock::now();
    const TaskAssignmentSolution solution = solve(problem, 1.3, 1.0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_TRUE(solution.status == PlanningStatus::Infeasible || solution.status == PlanningStatus::Timeout)
        << toString(solution.status);
    EXPECT_LT(seconds, 5.0);
}

TEST_F(ECBSTATest, SameInputSameOutput)
{
    std::mt19937 rng(3);
    const TaskAssignmentProblem problem = randomProblem(rng, 8, 8, 7, 7, 8, 2);
    const TaskAssignmentSolution first = solve(problem, 1.3);
    const TaskAssignmentSolution second = solve(problem, 1.3);
    ASSERT_EQ(first.status, PlanningStatus::Solved) << first.message;
    EXPECT_EQ(first.taskOfRobot, second.taskOfRobot);
    EXPECT_EQ(first.paths, second.paths);
    EXPECT_EQ(first.highLevelExpansions, second.highLevelExpansions);
}

TEST_F(ECBSTATest, DeclaresItsParameters)
{
    auto grid = std::make_shared<GridMap>(2, 2);
    TaskAssignmentProblem problem;
    problem.grid = grid;
    problem.starts = {{0, 0}};
    problem.tasks = {{{1, 1}}};
    ECBSTA solver(problem);
    EXPECT_TRUE(solver.params().setParam("suboptimality", "1.7"));
    EXPECT_DOUBLE_EQ(solver.getSuboptimality(), 1.7);
    EXPECT_TRUE(solver.params().setParam("max_assignments", "3"));
    EXPECT_EQ(solver.getMaxAssignments(), 3u);
    EXPECT_THROW(solver.setSuboptimality(0.9), ompl::Exception);
    EXPECT_FALSE(solver.getTargetReasoning());
    EXPECT_TRUE(solver.params().setParam("target_reasoning", "1"));
    EXPECT_TRUE(solver.getTargetReasoning());
}

TEST_F(ECBSTATest, TargetReasoningKeepsTheOptimum)
{
    // Random tiny instances (both objectives) against the joint Dijkstra, with target reasoning on.
    std::mt19937 rng(777);
    int interacting = 0;
    for (int trial = 0; trial < 60; ++trial)
    {
        const bool three = trial % 4 == 3;
        const int width = 3 + static_cast<int>(rng() % 2);
        const int height = three ? 3 : 2 + static_cast<int>(rng() % 2);
        TaskAssignmentProblem problem =
            randomProblem(rng, width, height, three ? 3 : 2, three ? 2 + rng() % 2 : 1 + rng() % 3,
                          static_cast<int>(rng() % 2), three ? 1 + static_cast<int>(rng() % 2) : 2);
        problem.goalWaitsFree = trial % 2 == 1;
        const long optimum = bruteForceOptimum(problem);
        if (optimum == kInfeasible)
            continue;
        if (optimum > cheapestAssignment(problem))
            ++interacting;
        ECBSTA solver(problem);
        solver.setSuboptimality(1.0);
        solver.setTargetReasoning(true);
        const TaskAssignmentSolution solution = solver.solve(ompl::base::timedPlannerTerminationCondition(2.0));
        SCOPED_TRACE("trial " + std::to_string(trial));
        ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
        EXPECT_EQ(solution.cost, optimum);
        EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));
    }
    EXPECT_GT(interacting, 5);

    // A corridor (row 0) with one niche at (6, 1). Robot 0's goal (3, 0) is on robot 1's way from
    // (0, 0) to (9, 0), and robot 0 gets there first: it must make way and come back.
    auto grid = std::make_shared<GridMap>(10, 2);
    for (int x = 0; x < 10; ++x)
        if (x != 6)
            grid->setBlocked({x, 1});
    TaskAssignmentProblem problem;
    problem.grid = grid;
    problem.starts = {{4, 0}, {0, 0}};
    problem.tasks = {{{3, 0}}, {{9, 0}}};
    problem.eligible = {{true, false}, {false, true}};
    for (bool goalWaitsFree : {false, true})
    {
        problem.goalWaitsFree = goalWaitsFree;
        const long optimum = bruteForceOptimum(problem);
        SCOPED_TRACE(goalWaitsFree ? "goal waits free" : "rest time");
        ASSERT_NE(optimum, kInfeasible);
        std::size_t expansions[2] = {0, 0};
        for (bool target : {false, true})
        {
            ECBSTA solver(problem);
            solver.setSuboptimality(1.0);
            solver.setTargetReasoning(target);
            const TaskAssignmentSolution solution = solver.solve(ompl::base::timedPlannerTerminationCondition(10.0));
            ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
            EXPECT_EQ(solution.cost, optimum);
            EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));
            expansions[target ? 1 : 0] = solution.highLevelExpansions;
        }
        std::cout << "high-level expansions without / with target reasoning: " << expansions[0] << " / "
                  << expansions[1] << "\n";
        // Both searches split on the target conflict; neither may lose the optimum.
        EXPECT_GT(expansions[0], 1u);
        EXPECT_GT(expansions[1], 1u);
    }
}

namespace
{
    /** Crowded instances where the focal search needs many expansions, so that repairs happen. */
    std::vector<TaskAssignmentProblem> crowdedProblems(unsigned int seed, int count)
    {
        std::mt19937 rng(seed);
        std::vector<TaskAssignmentProblem> problems;
        for (int trial = 0; trial < count; ++trial)
        {
            const std::size_t robots = 5 + rng() % 4;
            TaskAssignmentProblem problem = randomProblem(rng, 6, 5, robots, robots - rng() % 3, 4, 1 + rng() % 2);
            problem.goalWaitsFree = trial % 2 == 0;
            problems.push_back(std::move(problem));
        }
        return problems;
    }
}  // namespace

TEST_F(ECBSTATest, RepairedSolutionsAreConflictFreeAndWithinTheBound)
{
    // Repair from the first expansion on: every solution it returns must pass the independent checker
    // and keep cost <= w * lower bound, with blocks, idle robots and both objectives.
    int repaired = 0;
    int solved = 0;
    for (const TaskAssignmentProblem &problem : crowdedProblems(41, 40))
    {
        ECBSTA solver(problem);
        solver.setSuboptimality(1.1);
        solver.setRepairAfter(1);
        const TaskAssignmentSolution solution = solver.solve(ompl::base::timedPlannerTerminationCondition(3.0));
        if (!solution.solved())
            continue;
        ++solved;
        repaired += solution.repaired ? 1 : 0;
        EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));
        EXPECT_LE(static_cast<double>(solution.cost), 1.1 * static_cast<double>(solution.lowerBound) + 1e-9);
    }
    EXPECT_GT(solved, 30);
    EXPECT_GT(repaired, 5) << "the sample must exercise the repair";
    std::cout << solved << " solved, " << repaired << " repaired\n";
}

TEST_F(ECBSTATest, RepairKeepsTheBoundAgainstTheOptimum)
{
    // Tiny instances with a joint Dijkstra reference: a repaired solution is never dearer than w times
    // the true optimum.
    std::mt19937 rng(1234);
    int repaired = 0;
    for (int trial = 0; trial < 200; ++trial)
    {
        TaskAssignmentProblem problem =
            randomProblem(rng, 3 + static_cast<int>(rng() % 2), 3, 3, 2 + rng() % 2, static_cast<int>(rng() % 2), 1);
        problem.goalWaitsFree = trial % 2 == 1;
        const long optimum = bruteForceOptimum(problem);
        if (optimum == kInfeasible)
            continue;
        ECBSTA solver(problem);
        solver.setSuboptimality(1.2);
        solver.setRepairAfter(1);
        const TaskAssignmentSolution solution = solver.solve(ompl::base::timedPlannerTerminationCondition(5.0));
        SCOPED_TRACE("trial " + std::to_string(trial));
        ASSERT_TRUE(solution.solved()) << solution.message;
        repaired += solution.repaired ? 1 : 0;
        EXPECT_LE(static_cast<double>(solution.cost), 1.2 * static_cast<double>(optimum) + 1e-9);
        EXPECT_LE(solution.lowerBound, optimum);
        EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));
    }
    EXPECT_GT(repaired, 5);
    std::cout << repaired << " repaired\n";
}

TEST_F(ECBSTATest, ImprovementOnlyLowersTheCost)
{
    // The same search with and without the improvement after it: same assignment, never dearer, valid,
    // and cheaper somewhere in the sample.
    int cheaper = 0;
    for (const TaskAssignmentProblem &problem : crowdedProblems(7, 30))
    {
        ECBSTA plain(problem);
        plain.setSuboptimality(1.3);
        plain.setImprovementSweeps(0);
        plain.setImprovementIterations(0);
        ECBSTA improved(problem);
        improved.setSuboptimality(1.3);
        const TaskAssignmentSolution before = plain.solve(ompl::base::timedPlannerTerminationCondition(10.0));
        const TaskAssignmentSolution after = improved.solve(ompl::base::timedPlannerTerminationCondition(10.0));
        ASSERT_EQ(before.solved(), after.solved());
        if (!before.solved())
            continue;
        EXPECT_EQ(before.improvementSaved, 0);
        EXPECT_EQ(after.taskOfRobot, before.taskOfRobot);
        EXPECT_EQ(after.cost, before.cost - after.improvementSaved);
        EXPECT_LE(after.cost, before.cost);
        EXPECT_GE(after.cost, after.assignmentCost);
        EXPECT_TRUE(checkSolution(problem, after).empty()) << describe(checkSolution(problem, after));
        cheaper += after.cost < before.cost ? 1 : 0;
    }
    EXPECT_GT(cheaper, 3);
}

TEST_F(ECBSTATest, RepairSolvesTheBundledInstanceWhereTheFocalSearchStalls)
{
    // libMultiRobotPlanning's g5_..._agents100_ex2 at w = 1.1 under its own objective: without the
    // repair every node within the bound keeps conflicts (the search runs out of time); with it a
    // conflict-free plan within w times the lower bound comes out after a few hundred expansions.
    const EcbsTaInstance instance =
        loadEcbsTaInstance(test::ecbsTaInstanceDir() + "g5_map_32by32_obst204_agents100_ex2.yaml");
    const TaskAssignmentProblem problem = instance.toProblem(true);
    ECBSTA solver(problem);
    solver.setSuboptimality(1.1);
    const TaskAssignmentSolution solution = solver.solve(ompl::base::timedPlannerTerminationCondition(120.0));
    ASSERT_TRUE(solution.solved()) << solution.message;
    EXPECT_TRUE(solution.repaired);
    EXPECT_LE(static_cast<double>(solution.cost), 1.1 * static_cast<double>(solution.lowerBound) + 1e-9);
    EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));

    // The stall itself: without the repair the search does not finish (measured: not in 30 s).
    ECBSTA unrepaired(problem);
    unrepaired.setSuboptimality(1.1);
    unrepaired.setRepairAfter(0);
    const TaskAssignmentSolution stalled = unrepaired.solve(ompl::base::timedPlannerTerminationCondition(2.0));
    EXPECT_FALSE(stalled.solved());
}

TEST_F(ECBSTATest, RepairMovesAnIdleRobotOutOfTheWay)
{
    // A corridor y = 0 from x = 0 to 4 with one pocket at (3, 1). Robot 1 goes from (0, 0) to (4, 0);
    // robot 0 has no task and stands at (2, 0): it has to step twice, into the pocket, to let robot 1
    // pass. Planned first, robot 0 stays put in the root, so the root has a conflict; the repair at the
    // first expansion must find the way out (two steps for a robot without a task), whichever objective.
    auto grid = std::make_shared<GridMap>(5, 2);
    for (int x : {0, 1, 2, 4})
        grid->setBlocked({x, 1});
    TaskAssignmentProblem problem;
    problem.grid = grid;
    problem.starts = {{2, 0}, {0, 0}};
    problem.tasks = {{{4, 0}}};
    problem.eligible = {{false}, {true}};
    for (bool goalWaitsFree : {false, true})
    {
        problem.goalWaitsFree = goalWaitsFree;
        // w = 1.5: the root's bound 4 lets the repair return the optimum 6 at once.
        ECBSTA solver(problem);
        solver.setSuboptimality(1.5);
        solver.setRepairAfter(1);
        const TaskAssignmentSolution solution = solver.solve(ompl::base::timedPlannerTerminationCondition(5.0));
        SCOPED_TRACE(goalWaitsFree ? "goal waits free" : "rest time");
        ASSERT_TRUE(solution.solved()) << solution.message;
        EXPECT_TRUE(solution.repaired);
        EXPECT_EQ(solution.cost, 6);
        EXPECT_EQ(solution.cost, bruteForceOptimum(problem));
        EXPECT_EQ(solution.paths[0].back(), (GridCell{3, 1}));
        EXPECT_TRUE(checkSolution(problem, solution).empty()) << describe(checkSolution(problem, solution));
    }
}
