// pushr assign: ECBS-TA task assignment on a PuSHR scenario (in rounds) or on an ECBS-TA instance of
// the original library (one shot), printing the assignment, its cost, the grid paths and the runtime.
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerTerminationCondition.h>

#include "CommandLine.h"
#include "Commands.h"
#include "ompl_pushr/assignment/AssignmentRanking.h"
#include "ompl_pushr/assignment/ECBSTA.h"
#include "ompl_pushr/assignment/ScenarioAssignment.h"
#include "ompl_pushr/io/EcbsTaFormat.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace po = boost::program_options;

namespace ompl_pushr::cli
{
    namespace
    {
        struct AssignSettings
        {
            double w{1.3};
            double timeLimit{30.0};
            double cellSize{0.0};
            std::string objective{"auto"};
            bool json{false};
            bool rank{false};
            std::string outputPath;
        };

        /** How many assignments rankAssignments() would list: per round, which min(n, left) robots take
            which of the blocks left, in order (a double, since it overflows anything else). */
        double assignmentCount(std::size_t robots, std::size_t blocks)
        {
            double count = 1.0;
            for (std::size_t left = blocks; left > 0 && robots > 0;)
            {
                const std::size_t taken = std::min(robots, left);
                for (std::size_t k = 0; k < taken; ++k)  // C(n, taken) * P(left, taken)
                    count *=
                        static_cast<double>(robots - k) / static_cast<double>(k + 1) * static_cast<double>(left - k);
                left -= taken;
            }
            return count;
        }

        /** Refuses --cell-size and --rank values the scenario cannot take (usage errors). */
        void checkScenarioOptions(const Scenario &scenario, const AssignSettings &settings)
        {
            if (settings.cellSize > 0.0)
                if (const std::string problem = gridLimitProblem(scenario.bounds, settings.cellSize,
                                                                 scenario.robotCount(), scenario.blockCount());
                    !problem.empty())
                {
                    std::ostringstream value;
                    value << settings.cellSize;
                    throw po::error("--cell-size " + value.str() + ": " + problem);
                }
            const double assignments = assignmentCount(scenario.robotCount(), scenario.blockCount());
            if (settings.rank && assignments > static_cast<double>(limits::kMaxRankedAssignments))
                throw po::error("--rank: " + scenario.name + " has about " + std::to_string(assignments) +
                                " assignments, more than the limit of " +
                                std::to_string(limits::kMaxRankedAssignments) + " that can be ranked");
        }

        nlohmann::json pathsJson(const std::vector<std::vector<GridCell>> &paths)
        {
            nlohmann::json out = nlohmann::json::array();
            for (const auto &path : paths)
            {
                nlohmann::json cells = nlohmann::json::array();
                for (const GridCell &cell : path)
                    cells.push_back({cell.x, cell.y});
                out.push_back(cells);
            }
            return out;
        }

        std::string pathText(const std::vector<GridCell> &path)
        {
            std::string text;
            for (std::size_t t = 0; t < path.size(); ++t)
                text += (t ? " " : "") + toString(path[t]);
            return text;
        }

        int exitCodeOf(PlanningStatus status)
        {
            return status == PlanningStatus::Solved ? static_cast<int>(kExitOk) : static_cast<int>(kExitNotSolved);
        }

        int assignInstance(const std::string &path, const std::string &text, const AssignSettings &settings,
                           const ompl::base::PlannerTerminationCondition &ptc)
        {
            const EcbsTaInstance instance = parseEcbsTaInstance(text, path);
            const bool goalWaitsFree = settings.objective != "rest-time";
            ECBSTA solver(instance.toProblem(goalWaitsFree));
            solver.setSuboptimality(settings.w);
            const TaskAssignmentSolution solution = solver.solve(ptc);
            const std::vector<GridCell> goals = instance.goals();
            if (!settings.outputPath.empty() && solution.solved())
                writeEcbsTaOutput(settings.outputPath, solution);

            if (settings.json)
            {
                nlohmann::json assignment = nlohmann::json::array();
                for (std::size_t i = 0; i < solution.taskOfRobot.size(); ++i)
                {
                    const int task = solution.taskOfRobot[i];
                    assignment.push_back(
                        {{"robot", i},
                         {"name", instance.agents[i].name},
                         {"tasks", task >= 0 ? nlohmann::json::array({task}) : nlohmann::json::array()}});
                }
                nlohmann::json goalsJson = nlohmann::json::array();
                for (const GridCell &goal : goals)
                    goalsJson.push_back({goal.x, goal.y});
                nlohmann::json out{{"command", "assign"},
                                   {"input_format", "ecbs_ta"},
                                   {"status", toString(solution.status)},
                                   {"message", solution.message},
                                   {"w", settings.w},
                                   {"objective", goalWaitsFree ? "original" : "rest-time"},
                                   {"assignment", assignment},
                                   {"goals", goalsJson},
                                   {"cost", solution.cost},
                                   {"lower_bound", solution.lowerBound},
                                   {"assignment_cost", solution.assignmentCost},
                                   {"makespan", solution.makespan()},
                                   {"runtime_s", solution.runtime},
                                   {"high_level_expansions", solution.highLevelExpansions},
                                   {"low_level_expansions", solution.lowLevelExpansions},
                                   {"assignments_opened", solution.assignmentsOpened},
                                   {"paths", pathsJson(solution.paths)}};
                std::cout << out.dump(2) << "\n";
                return exitCodeOf(solution.status);
            }

            std::cout << instance.name << ": " << instance.agents.size() << " agents, " << goals.size() << " goals, "
                      << instance.width << " x " << instance.height << " map, " << instance.obstacles.size()
                      << " obstacles\n"
                      << solver.getName() << " (w = " << settings.w << ", "
                      << (goalWaitsFree ? "waits at the goal free" : "cost = rest time")
                      << "): " << toString(solution.status) << " in " << std::fixed << std::setprecision(4)
                      << solution.runtime << " s" << std::defaultfloat << "\n";
            if (!solution.solved())
            {
                std::cout << "  " << solution.message << "\n";
                return exitCodeOf(solution.status);
            }
            std::cout << "cost " << solution.cost << " (lower bound " << solution.lowerBound << ", assignment cost "
                      << solution.assignmentCost << "), makespan " << solution.makespan() << "\n"
                      << "assignment (agent -> goal):\n";
            for (std::size_t i = 0; i < solution.taskOfRobot.size(); ++i)
            {
                const int task = solution.taskOfRobot[i];
                std::cout << "  " << instance.agents[i].name << " -> "
                          << (task >= 0 ? "goal " + std::to_string(task) + " " + toString(goals[task]) : "none")
                          << "\n";
            }
            std::cout << "grid paths:\n";
            for (std::size_t i = 0; i < solution.paths.size(); ++i)
                std::cout << "  " << instance.agents[i].name << ": " << pathText(solution.paths[i]) << "\n";
            if (!settings.outputPath.empty())
                std::cout << "wrote " << settings.outputPath << "\n";
            return exitCodeOf(solution.status);
        }

        int assignPushrScenario(const std::string &path, const std::string &text, const AssignSettings &settings,
                                const ompl::base::PlannerTerminationCondition &ptc)
        {
            const Scenario scenario = parseScenario(text, path);
            checkScenarioOptions(scenario, settings);
            AssignmentOptions options;
            options.suboptimality = settings.w;
            options.cellSize = settings.cellSize;
            options.goalWaitsFree = settings.objective == "original";
            const ScenarioAssignment result = assignScenario(scenario, options, ptc);
            std::vector<RankedAssignment> ranking;
            if (settings.rank)
                ranking = rankAssignments(scenario, options, limits::kMaxRankedAssignments);
            const auto robotName = [&](std::size_t i) { return scenario.robots[i].name; };
            const auto blockName = [&](int j)
            {
                const std::string &name = scenario.blocks[static_cast<std::size_t>(j)].name;
                return name.empty() ? "block" + std::to_string(j + 1) : name;
            };

            if (settings.json)
            {
                nlohmann::json assignment = nlohmann::json::array();
                for (std::size_t i = 0; i < scenario.robotCount(); ++i)
                    assignment.push_back({{"robot", i}, {"name", robotName(i)}, {"tasks", result.blocksOfRobot[i]}});
                nlohmann::json rounds = nlohmann::json::array();
                for (const AssignmentRound &round : result.rounds)
                    rounds.push_back({{"task_of_robot", round.taskOfRobot},
                                      {"cost", round.cost},
                                      {"assignment_cost", round.assignmentCost},
                                      {"lower_bound", round.lowerBound},
                                      {"paths", pathsJson(round.paths)}});
                nlohmann::json out{{"command", "assign"},
                                   {"input_format", "pushr"},
                                   {"status", toString(result.status)},
                                   {"message", result.message},
                                   {"w", settings.w},
                                   {"cell_size", result.grid ? result.grid->cellSize() : 0.0},
                                   {"assignment", assignment},
                                   {"cost", result.cost},
                                   {"runtime_s", result.runtime},
                                   {"rounds", rounds}};
                if (settings.rank)
                {
                    nlohmann::json ranked = nlohmann::json::array();
                    for (const RankedAssignment &entry : ranking)
                        ranked.push_back({{"blocks_of_robot", entry.blocksOfRobot}, {"cost", entry.cost}});
                    out["ranking"] = ranked;
                    out["median_rank"] = (ranking.size() - 1) / 2;
                }
                std::cout << out.dump(2) << "\n";
                return exitCodeOf(result.status);
            }

            std::cout << scenario.name << ": " << scenario.robotCount() << " robots, " << scenario.blockCount()
                      << " blocks";
            if (result.grid)
                std::cout << ", grid " << result.grid->width() << " x " << result.grid->height() << " ("
                          << result.grid->cellSize() << " m cells)";
            std::cout << "\nECBS-TA (w = " << settings.w << "): " << toString(result.status) << " in " << std::fixed
                      << std::setprecision(4) << result.runtime << " s" << std::defaultfloat << ", "
                      << result.rounds.size() << " round(s), cost " << result.cost << "\n";
            if (result.status != PlanningStatus::Solved)
                std::cout << "  " << result.message << "\n";
            for (std::size_t r = 0; r < result.rounds.size(); ++r)
            {
                const AssignmentRound &round = result.rounds[r];
                std::cout << "round " << r + 1 << ": assignment cost " << round.assignmentCost << ", path cost "
                          << round.cost << " (lower bound " << round.lowerBound << ")\n";
                for (std::size_t i = 0; i < round.taskOfRobot.size(); ++i)
                    std::cout << "  " << robotName(i) << " -> "
                              << (round.taskOfRobot[i] >= 0 ? blockName(round.taskOfRobot[i]) : std::string("idle"))
                              << "\n";
            }
            if (result.status == PlanningStatus::Solved)
            {
                std::cout << "assignment (robot -> blocks in order):\n";
                for (std::size_t i = 0; i < scenario.robotCount(); ++i)
                {
                    std::cout << "  " << robotName(i) << ":";
                    for (int block : result.blocksOfRobot[i])
                        std::cout << " " << blockName(block);
                    std::cout << (result.blocksOfRobot[i].empty() ? " (idle)\n" : "\n");
                }
                std::cout << "grid paths:\n";
                for (std::size_t r = 0; r < result.rounds.size(); ++r)
                    for (std::size_t i = 0; i < result.rounds[r].paths.size(); ++i)
                        std::cout << "  round " << r + 1 << " " << robotName(i) << ": "
                                  << pathText(result.rounds[r].paths[i]) << "\n";
            }
            if (settings.rank && !ranking.empty())
            {
                const RankedAssignment &median = medianAssignment(ranking);
                const auto describe = [&](const RankedAssignment &entry)
                {
                    std::string text;
                    for (std::size_t i = 0; i < entry.blocksOfRobot.size(); ++i)
                    {
                        text += (i ? ", " : "") + robotName(i) + ":";
                        for (int block : entry.blocksOfRobot[i])
                            text += " " + blockName(block);
                    }
                    return text;
                };
                std::cout << "ranking: " << ranking.size() << " assignments; cheapest " << ranking.front().cost << " ("
                          << describe(ranking.front()) << "), median " << median.cost << " (" << describe(median)
                          << "), dearest " << ranking.back().cost << "\n";
            }
            return exitCodeOf(result.status);
        }
    }  // namespace

    int runAssign(const std::vector<std::string> &arguments)
    {
        AssignSettings settings;
        CommandLine line("assign",
                         "usage: pushr assign INPUT.yaml [--w 1.3] [--time-limit S] [--json]\n\n"
                         "ECBS-TA task assignment. INPUT is a PuSHR scenario (blocks are assigned in rounds, each "
                         "block a task [block cell, goal cell] on a grid of 1/scale m cells) or an ECBS-TA instance of "
                         "libMultiRobotPlanning (top-level `map` and `agents`; one shot). Exits 3 if not solved");
        line.number("w", &settings.w, Range<double>::atLeast(1.0), "suboptimality bound (>= 1)");
        line.timeLimit(&settings.timeLimit, "seconds of the whole run, reading the input included");
        line.number("cell-size", &settings.cellSize, Range<double>::atLeast(0.0),
                    "grid cell in metres for PuSHR scenarios (0 = 1/scale)");
        line.choice("objective", &settings.objective, {"auto", "rest-time", "original"},
                    "rest-time (a robot costs the time it comes to rest), original (waiting at the goal is free, as "
                    "libMultiRobotPlanning), or auto (original for ECBS-TA instances, rest-time for PuSHR "
                    "scenarios)");
        line.flag("rank", "also rank every assignment of a (small) PuSHR scenario by cost");
        line.output("output,o", OutputKind::File, "ECBS-TA instances: write the solution in the original's YAML schema",
                    Presence::Optional);
        line.flag("json", "print one JSON object instead of the text report");
        line.input("input", "input file");

        return runCommand(line, arguments,
                          [&]
                          {
                              // The limit covers reading the input and setting the search up too.
                              const ompl::base::PlannerTerminationCondition ptc =
                                  timeLimitCondition(settings.timeLimit);
                              settings.json = line.has("json");
                              settings.rank = line.has("rank");
                              settings.outputPath = line.text("output").value_or("");
                              const std::string path = *line.text("input");
                              const std::string text = readInputFile(path, "a PuSHR scenario or an ECBS-TA instance");
                              if (looksLikeEcbsTaInstance(text))
                              {
                                  if (settings.rank)
                                      throw po::error("--rank needs a PuSHR scenario");
                                  return assignInstance(path, text, settings, ptc);
                              }
                              if (!settings.outputPath.empty())
                                  throw po::error("--output needs an ECBS-TA instance");
                              return assignPushrScenario(path, text, settings, ptc);
                          });
    }
}  // namespace ompl_pushr::cli
