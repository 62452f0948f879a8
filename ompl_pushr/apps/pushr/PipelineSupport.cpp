#include "PipelineSupport.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "Commands.h"
#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/ScenarioJson.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace ompl_pushr::cli
{
    namespace
    {
        nlohmann::json finiteOrNull(double value)
        {
            return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
        }
    }  // namespace

    int runPipelineCommand(CommandLine &line, const std::vector<std::string> &arguments,
                           ScenarioArgument scenarioArgument,
                           const std::function<int(const PipelineInvocation &)> &body)
    {
        PushrPlannerParameters defaults;
        double timeLimit = defaults.totalTimeLimit;
        std::string assignment = "ta";
        double bumperFriction = std::numeric_limits<double>::quiet_NaN();  // nan: the scenario's
        line.number("bumper-friction", &bumperFriction, Range<double>::aboveUpTo(0.0, 5.0),
                    "bumper-block friction, replacing the scenario's physics (nan: the scenario's, whose default "
                    "0.2545 gives the paper's stable push limit of 0.17 rad)");
        double stepDuration = defaults.stepDuration;
        line.number("step", &stepDuration, Range<double>::between(0.0, 2.0),
                    "seconds per CL-CBS step (0: 1/scale, but no finer than 0.5 s: a finer step only deepens the "
                    "search of plans that are checked continuously anyway)");
        line.timeLimit(&timeLimit, "seconds of the whole run up to the plan, loading the scenario included");
        line.choice("assignment", &assignment, {"ta", "given"},
                    "ta: ECBS-TA assigns the blocks (PuSHR); given: the file's own assignment (format A), or block j "
                    "to robot j mod n (format B)");
        line.input("scenario", "scenario file",
                   scenarioArgument == ScenarioArgument::Required ? Presence::Required : Presence::Optional);
        return runCommand(line, arguments,
                          [&]
                          {
                              PipelineInvocation invocation;
                              invocation.deadline = timeLimitCondition(timeLimit);
                              invocation.line = &line;
                              invocation.json = line.has("json");
                              invocation.parameters.totalTimeLimit = timeLimit;
                              invocation.parameters.segmentTimeLimit =
                                  std::min(invocation.parameters.segmentTimeLimit, timeLimit);
                              invocation.parameters.useGivenAssignment = assignment == "given";
                              invocation.parameters.stepDuration = stepDuration;
                              if (std::isfinite(bumperFriction))
                                  invocation.bumperFriction = bumperFriction;
                              return body(invocation);
                          });
    }

    Scenario PipelineInvocation::loadScenario(const std::string &path) const
    {
        Scenario scenario = ompl_pushr::loadScenario(path);
        if (bumperFriction)
            scenario.physics.contact.bumperFriction = *bumperFriction;
        return scenario;
    }

    nlohmann::json physicsJson(const Scenario &scenario, const Plan &plan, const MPCParameters &mpc)
    {
        const double blockSize = scenario.blocks.empty() ? 0.1 : scenario.blocks.front().size;
        MPCParameters pushing = mpc;
        pushing.physics = scenario.physics;
        pushing.blockSize = blockSize;
        nlohmann::json json = toJson(scenario.physics, blockSize);
        json["planned_push_steering_rad"] =
            plan.pushSteering.empty() ? nlohmann::json(nullptr) : nlohmann::json(plan.pushSteering.front());
        json["mpc_max_push_steering_rad"] = pushing.pushSteering();
        json["arena_margin"] = scenario.arenaMargin;
        return json;
    }

    std::string paperScenarioName(const std::string &scenarioName)
    {
        // The inferred correspondence of docs/original-pushr.md §2.3 / data/scenarios/README.md.
        static const std::vector<std::pair<std::string, std::string>> names = {
            {"ex1", "S2.a"}, {"ex4", "S2.b"}, {"ex2", "S3.a"}, {"ex5", "S3.b"},
            {"ex9", "S3.c"}, {"ex3", "S4.a"}, {"ex6", "S4.b"}, {"ex8", "S4.c"}};
        for (const auto &[file, paper] : names)
            if (file == scenarioName)
                return paper;
        return "";
    }

    std::string blockName(const Scenario &scenario, int block)
    {
        if (block < 0 || static_cast<std::size_t>(block) >= scenario.blockCount())
            return "?";
        const std::string &name = scenario.blocks[block].name;
        return name.empty() ? "block" + std::to_string(block + 1) : name;
    }

    std::vector<std::string> deliveredBlockNames(const Scenario &scenario)
    {
        std::vector<std::string> names;
        for (std::size_t j = 0; j < scenario.blockCount(); ++j)
            if (isAtGoal(scenario.blocks[j]))
                names.push_back(blockName(scenario, static_cast<int>(j)));
        return names;
    }

    std::string describeAssignment(const Scenario &scenario, const Plan &plan, const std::string &indent)
    {
        std::ostringstream out;
        for (std::size_t i = 0; i < scenario.robotCount(); ++i)
        {
            out << indent << scenario.robots[i].name << "  ";
            const std::vector<int> none;
            const std::vector<int> &blocks = i < plan.blocksOfRobot.size() ? plan.blocksOfRobot[i] : none;
            if (blocks.empty())
                out << "(idle)";
            for (std::size_t k = 0; k < blocks.size(); ++k)
                out << (k == 0 ? "" : ", then ") << blockName(scenario, blocks[k]);
            out << "\n";
        }
        const std::vector<std::string> delivered = deliveredBlockNames(scenario);
        for (std::size_t k = 0; k < delivered.size(); ++k)
            out << (k == 0 ? indent + "already on its goal: " : ", ") << delivered[k]
                << (k + 1 == delivered.size() ? "\n" : "");
        return out.str();
    }

    nlohmann::json assignmentJson(const Scenario &scenario, const Plan &plan)
    {
        nlohmann::json robots = nlohmann::json::array();
        for (std::size_t i = 0; i < scenario.robotCount(); ++i)
        {
            nlohmann::json blocks = nlohmann::json::array();
            if (i < plan.blocksOfRobot.size())
                for (int block : plan.blocksOfRobot[i])
                    blocks.push_back(blockName(scenario, block));
            robots.push_back({{"name", scenario.robots[i].name}, {"blocks", blocks}});
        }
        return {{"source", plan.assignmentSource},
                {"rounds", plan.rounds},
                {"robots", robots},
                {"delivered_at_start", deliveredBlockNames(scenario)}};
    }

    std::string planStatusName(const Plan &plan)
    {
        return plan.solved() && !plan.valid ? "invalid" : toString(plan.status);
    }

    std::string planFailure(const Plan &plan)
    {
        if (!plan.solved())
            return std::string("planning ") + toString(plan.status) + ": " + plan.message;
        if (!plan.valid)
            return "the plan fails validation: " +
                   (plan.violations.empty() ? std::string("(no details)") : plan.violations.front());
        return "";
    }

    nlohmann::json planSummaryJson(const Scenario &scenario, const Plan &plan)
    {
        return {{"status", planStatusName(plan)},
                {"valid", plan.valid},
                {"planning_time_s", plan.planningTime},
                {"makespan_s", plan.makespan},
                {"assignment", assignmentJson(scenario, plan)}};
    }

    int reportPlanFailure(const std::string &prefix, const Scenario &scenario, const std::string &failure,
                          bool printJson, const nlohmann::json &json)
    {
        if (printJson)
            std::cout << json.dump(2) << "\n";
        std::cerr << prefix << ": " << scenario.name << ": " << failure << "\n";
        return static_cast<int>(kExitNotSolved);
    }

    nlohmann::json trialSummaryJson(const MonteCarloSummary &summary)
    {
        return {{"trials", summary.trials},
                {"successes", summary.successes},
                {"success_rate", summary.successRate},
                {"makespan_mean_s", finiteOrNull(summary.makespanMean)},
                {"makespan_std_s", finiteOrNull(summary.makespanStd)},
                {"min_distance_mean_m", finiteOrNull(summary.minDistanceMean)},
                {"min_distance_std_m", finiteOrNull(summary.minDistanceStd)},
                {"collisions", summary.collisions},
                {"timeouts", summary.timeouts},
                {"worst_block_error_m", summary.worstBlockError},
                {"runtime_s", summary.runtime}};
    }

    ExecutedTraces executedTraces(const TrialTrace &trace)
    {
        ExecutedTraces traces;
        for (const auto &sample : trace.carPoses)
        {
            traces.robots.resize(std::max(traces.robots.size(), sample.size()));
            for (std::size_t i = 0; i < sample.size(); ++i)
                traces.robots[i].push_back(sample[i]);
        }
        for (const auto &sample : trace.blockPoses)
        {
            traces.blocks.resize(std::max(traces.blocks.size(), sample.size()));
            for (std::size_t j = 0; j < sample.size(); ++j)
                traces.blocks[j].push_back(sample[j]);
        }
        return traces;
    }

    void writeOutput(const std::string &path, const std::string &option, const std::string &content)
    {
        try
        {
            AtomicFileWriter writer(path);
            writer.stream() << content;
            writer.commit();
        }
        catch (const OutputTargetError &)
        {
            throw;  // changed since the command line was checked: still a usage error
        }
        catch (const std::runtime_error &e)
        {
            throw InputError(path, option, std::string("cannot be written: ") + e.what());
        }
    }

    TrialProgressCallback stderrProgress(const std::string &label)
    {
        const bool terminal = ::isatty(STDERR_FILENO) != 0;
        return [label, terminal](std::size_t finished, std::size_t total)
        {
            if (terminal)
            {
                std::cerr << "\r" << label << ": trial " << finished << "/" << total << std::flush;
                if (finished == total)
                    std::cerr << "\n";
            }
            else if (finished == total || (total >= 10 && finished % (total / 10) == 0))
                std::cerr << label << ": trial " << finished << "/" << total << "\n";
        };
    }
}  // namespace ompl_pushr::cli
