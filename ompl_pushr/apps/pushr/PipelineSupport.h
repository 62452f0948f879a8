#ifndef OMPL_PUSHR_APPS_PUSHR_PIPELINE_SUPPORT_H
#define OMPL_PUSHR_APPS_PUSHR_PIPELINE_SUPPORT_H

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerTerminationCondition.h>

#include "CommandLine.h"

#include "ompl_pushr/io/PlanSvg.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "ompl_pushr/pipeline/MonteCarloTrials.h"
#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/scenario/Scenario.h"

// What `pushr plan`, `pushr simulate` and `pushr run` share: their command line, planner options,
// and how a plan and a set of trials are described to the user.
namespace ompl_pushr::cli
{
    /** \brief Whether a pipeline command needs its positional scenario file or has a default. */
    enum class ScenarioArgument
    {
        Required,
        Optional
    };

    /** \brief What a pipeline command's body gets: its command line, whether --json was given, the
        planner parameters the options select, and the deadline of --time-limit, which started with
        the command (loading the scenario counts). */
    struct PipelineInvocation
    {
        const CommandLine *line{nullptr};
        bool json{false};
        PushrPlannerParameters parameters;
        ompl::base::PlannerTerminationCondition deadline{ompl::base::plannerNonTerminatingCondition()};
        /** \brief --bumper-friction, when given: replaces the scenario's. */
        std::optional<double> bumperFriction;

        /** \brief Loads the scenario file with the command line's physics overrides applied. */
        Scenario loadScenario(const std::string &path) const;
    };

    /** \brief {"bumper_friction", "floor_friction", "support", "block_size", "stable_push_steering_rad",
        "planned_push_steering_rad", "mpc_max_push_steering_rad", "arena_margin"}: the one physics of a run. */
    nlohmann::json physicsJson(const Scenario &scenario, const Plan &plan, const MPCParameters &mpc);

    /** \brief Runs a pipeline command under runCommand(). \e line holds the command's own options
        (--json among them); the planner options (--time-limit, --assignment) and a positional
        "scenario" input are added to it. */
    int runPipelineCommand(CommandLine &line, const std::vector<std::string> &arguments,
                           ScenarioArgument scenarioArgument,
                           const std::function<int(const PipelineInvocation &)> &body);

    /** \brief The paper's name of a shared scenario ("S4.a" for ex3), or "" for others. */
    std::string paperScenarioName(const std::string &scenarioName);

    /** \brief The block's name in the file ("task2", "block1"). */
    std::string blockName(const Scenario &scenario, int block);

    /** \brief The blocks that start on their goals (isAtGoal()): delivered without a robot. */
    std::vector<std::string> deliveredBlockNames(const Scenario &scenario);

    /** \brief One line per robot: "car1  block3 -> block1" or "car4  (idle)", then the blocks that are
        already on their goals. */
    std::string describeAssignment(const Scenario &scenario, const Plan &plan, const std::string &indent);

    /** \brief {"source", "rounds" (block indices, -1 idle), "robots": [{"name", "blocks": [names]}],
        "delivered_at_start": [names]}. */
    nlohmann::json assignmentJson(const Scenario &scenario, const Plan &plan);

    /** \brief The plan's status for the JSON output: "solved", "timeout", "infeasible", or "invalid" for a
        solved plan the validator rejects. */
    std::string planStatusName(const Plan &plan);

    /** \brief Why a plan is unusable (not solved, or rejected by the validator), or "" if it is fine. */
    std::string planFailure(const Plan &plan);

    /** \brief The plan part of the JSON output: status, valid, planning_time_s, makespan_s, assignment. */
    nlohmann::json planSummaryJson(const Scenario &scenario, const Plan &plan);

    /** \brief Reports an unusable plan: \e json on stdout if \e printJson, and "prefix: scenario: failure"
        on stderr. Returns the exit code, kExitNotSolved. */
    int reportPlanFailure(const std::string &prefix, const Scenario &scenario, const std::string &failure,
                          bool printJson, const nlohmann::json &json);

    /** \brief The study part of the JSON output: trials, success_rate, makespan_mean_s, makespan_std_s,
        min_distance_mean_m, min_distance_std_m (null when undefined), collisions, timeouts. */
    nlohmann::json trialSummaryJson(const MonteCarloSummary &summary);

    /** \brief The executed poses of a traced trial, for the SVG. */
    ExecutedTraces executedTraces(const TrialTrace &trace);

    /** \brief Writes \e content to an output the command line checked already (atomically; in place for
        /dev/null or /dev/stdout). A write that fails now (the disk is full, the folder went away) is an
        InputError naming the option, exit 1. */
    void writeOutput(const std::string &path, const std::string &option, const std::string &content);

    /** \brief A progress callback that redraws "label: done/total" on stderr (only when stderr is a
        terminal does it overwrite the line; otherwise it prints every tenth). */
    TrialProgressCallback stderrProgress(const std::string &label);
}  // namespace ompl_pushr::cli

#endif
