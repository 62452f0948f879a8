#include <gtest/gtest.h>

#include <filesystem>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <yaml-cpp/yaml.h>

#include "AssignmentTestSupport.h"
#include "ompl_pushr/assignment/ECBSTA.h"
#include "ompl_pushr/io/EcbsTaFormat.h"
#include "ompl_pushr/io/InputError.h"
#include "support/TestData.h"

using namespace ompl_pushr;

namespace
{
    const std::string kInstances = ompl_pushr::test::ecbsTaInstanceDir();

    const char *kSmall = R"(map:
  dimensions: [4, 3]
  obstacles:
  - [1, 1]
agents:
- name: a
  start: [0, 0]
  potentialGoals:
  - [3, 2]
  - [3, 0]
- name: b
  start: [0, 2]
  potentialGoals:
  - [3, 0]
)";

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    }

    void expectInputError(const std::string &text, const std::string &key)
    {
        try
        {
            parseEcbsTaInstance(text, "bad.yaml");
            ADD_FAILURE() << "accepted input with a bad " << key;
        }
        catch (const InputError &error)
        {
            EXPECT_EQ(error.file(), "bad.yaml");
            EXPECT_EQ(error.key(), key) << error.what();
        }
    }
}  // namespace

TEST(EcbsTaFormat, ReadsAgentsGoalsAndObstacles)
{
    const EcbsTaInstance instance = parseEcbsTaInstance(kSmall, "dir/small.yaml");
    EXPECT_EQ(instance.name, "small");
    EXPECT_EQ(instance.width, 4);
    EXPECT_EQ(instance.height, 3);
    ASSERT_EQ(instance.agents.size(), 2u);
    EXPECT_EQ(instance.agents[1].name, "b");
    EXPECT_EQ(instance.agents[1].start, (GridCell{0, 2}));
    // Goals in order of first appearance: (3, 2), (3, 0).
    EXPECT_EQ(instance.goals(), (std::vector<GridCell>{{3, 2}, {3, 0}}));
    const TaskAssignmentProblem problem = instance.toProblem();
    EXPECT_FALSE(problem.grid->isFree({1, 1}));
    EXPECT_EQ(problem.tasks, (std::vector<std::vector<GridCell>>{{{3, 2}}, {{3, 0}}}));
    EXPECT_EQ(problem.eligible, (std::vector<std::vector<bool>>{{true, true}, {false, true}}));
    EXPECT_FALSE(problem.pickupBlocksCell);
    EXPECT_TRUE(instance.toProblem(true).goalWaitsFree);

    ECBSTA solver(problem);
    const TaskAssignmentSolution solution = solver.solve(ompl::base::timedPlannerTerminationCondition(5.0));
    ASSERT_EQ(solution.status, PlanningStatus::Solved);
    EXPECT_EQ(solution.taskOfRobot, (std::vector<int>{0, 1}));  // b may only take (3, 0)
    EXPECT_TRUE(test::checkSolution(problem, solution).empty());
}

TEST(EcbsTaFormat, RejectsBadInputNamingTheKey)
{
    expectInputError("map: [1, 2", "");
    expectInputError("- 1\n- 2\n", "");
    expectInputError(replaced(kSmall, "dimensions: [4, 3]", "dimensions: [4]"), "map.dimensions");
    expectInputError(replaced(kSmall, "dimensions: [4, 3]", "dimensions: [0, 3]"), "map.dimensions");
    expectInputError(replaced(kSmall, "- [1, 1]", "- [1, 7]"), "map.obstacles[0]");
    expectInputError(replaced(kSmall, "  start: [0, 0]", "  start: [0.5, 0]"), "agents[0].start[0]");
    expectInputError(replaced(kSmall, "  start: [0, 0]", "  start: [9, 0]"), "agents[0].start");
    expectInputError(replaced(kSmall, "  start: [0, 2]", "  start: [0, 0]"), "agents[1].start");
    expectInputError(replaced(kSmall, "  - [3, 2]", "  - [3, nan]"), "agents[0].potentialGoals[0][1]");
    expectInputError(replaced(kSmall, "  - [3, 2]", "  - [4, 2]"), "agents[0].potentialGoals[0]");
    expectInputError(replaced(kSmall, "- name: b", "- colour: red\n  name: b"), "agents[1].colour");
    expectInputError(replaced(kSmall, "agents:", "extra: 1\nagents:"), "extra");
    expectInputError(replaced(kSmall, "  potentialGoals:\n  - [3, 0]\n", "  potentialGoals: []\n"),
                     "agents[1].potentialGoals");
    expectInputError("map:\n  dimensions: [2, 2]\n", "agents");
    EXPECT_THROW(loadEcbsTaInstance("/nonexistent/instance.yaml"), InputError);
    EXPECT_TRUE(looksLikeEcbsTaInstance(kSmall));
    EXPECT_FALSE(looksLikeEcbsTaInstance("num_agent: 2\nscale: 2\n"));
    EXPECT_FALSE(looksLikeEcbsTaInstance("map: [1, 2"));
}

TEST(EcbsTaFormat, AcceptsAPlainEcbsGoal)
{
    const EcbsTaInstance instance = parseEcbsTaInstance(
        "map: {dimensions: [3, 3], obstacles: []}\nagents:\n- {name: x, start: [0, 0], goal: [2, 2]}\n", "plain.yaml");
    ASSERT_EQ(instance.agents.size(), 1u);
    EXPECT_EQ(instance.agents[0].potentialGoals, (std::vector<GridCell>{{2, 2}}));
}

TEST(EcbsTaFormat, WritesTheOriginalOutputSchema)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const EcbsTaInstance instance = loadEcbsTaInstance(kInstances + "u_map_8by8_obst12_agents9_ex0.yaml");
    EXPECT_EQ(instance.agents.size(), 9u);
    EXPECT_EQ(instance.obstacles.size(), 12u);
    const TaskAssignmentProblem problem = instance.toProblem(true);
    ECBSTA solver(problem);
    const TaskAssignmentSolution solution = solver.solve(ompl::base::timedPlannerTerminationCondition(10.0));
    ASSERT_EQ(solution.status, PlanningStatus::Solved);
    EXPECT_TRUE(test::checkSolution(problem, solution).empty());
    EXPECT_LE(static_cast<double>(solution.cost), 1.3 * static_cast<double>(solution.lowerBound) + 1e-9);

    const std::string path = (std::filesystem::temp_directory_path() / "ecbs_ta_output_test.yaml").string();
    writeEcbsTaOutput(path, solution);
    const YAML::Node output = YAML::LoadFile(path);
    std::filesystem::remove(path);
    EXPECT_EQ(output["statistics"]["cost"].as<long>(), solution.cost);
    EXPECT_EQ(output["statistics"]["makespan"].as<int>(), solution.makespan());
    EXPECT_EQ(output["statistics"]["numTaskAssignments"].as<std::size_t>(), solution.assignmentsOpened);
    EXPECT_TRUE(output["statistics"]["runtime"].IsDefined());
    EXPECT_TRUE(output["statistics"]["highLevelExpanded"].IsDefined());
    EXPECT_TRUE(output["statistics"]["lowLevelExpanded"].IsDefined());
    ASSERT_EQ(output["schedule"].size(), 9u);
    for (std::size_t i = 0; i < 9; ++i)
    {
        const YAML::Node states = output["schedule"]["agent" + std::to_string(i)];
        ASSERT_EQ(states.size(), solution.paths[i].size());
        EXPECT_EQ(states[0]["x"].as<int>(), instance.agents[i].start.x);
        EXPECT_EQ(states[0]["y"].as<int>(), instance.agents[i].start.y);
        EXPECT_EQ(states[states.size() - 1]["t"].as<std::size_t>(), states.size() - 1);
    }
}

TEST(EcbsTaFormat, SolvesEveryBenchmarkFamilyOnItsSmallestInstance)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const char *name :
         {"u_map_8by8_obst12_agents19_ex0", "g5_map_32by32_obst204_agents20_ex0", "l_map_32by32_obst204_agents20_ex0",
          "nm_N5M10_map_8by8_ex0", "nm_N10M5_map_8by8_ex0", "nm_N30M20_map_32by32_ex0"})
    {
        const EcbsTaInstance instance = loadEcbsTaInstance(kInstances + name + ".yaml");
        for (bool goalWaitsFree : {false, true})
        {
            const TaskAssignmentProblem problem = instance.toProblem(goalWaitsFree);
            ECBSTA solver(problem);
            const TaskAssignmentSolution solution = solver.solve(ompl::base::timedPlannerTerminationCondition(20.0));
            SCOPED_TRACE(std::string(name) + (goalWaitsFree ? " free waits" : " rest time"));
            ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
            const auto problems = test::checkSolution(problem, solution);
            EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
            EXPECT_LE(static_cast<double>(solution.cost), 1.3 * static_cast<double>(solution.lowerBound) + 1e-9);
            EXPECT_GE(solution.cost, solution.assignmentCost);
            EXPECT_LE(solution.lowerBound, solution.cost);
        }
    }
}
