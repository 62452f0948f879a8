#ifndef OMPL_PUSHR_APPS_PUSHR_PIPELINE_SUPPORT_H
#define OMPL_PUSHR_APPS_PUSHR_PIPELINE_SUPPORT_H

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "ompl_pushr/io/AtomicFileWriter.h"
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

    /** \brief What a pipeline command's body gets: its parsed arguments, whether --json was given, and
        the planner parameters the options select. */
    struct PipelineInvocation
    {
        boost::program_options::variables_map values;
        bool json{false};
        PushrPlannerParameters parameters;
        /** \brief --bumper-friction, when given: replaces the scenario's. */
        std::optional<double> bumperFriction;

        /** \brief Loads the scenario file with the command line's physics overrides applied. */
        Scenario loadScenario(const std::string &path) const;
    };

    /** \brief {"bumper_friction", "floor_friction", "support", "block_size", "stable_push_steering_rad",
        "planned_push_steering_rad", "mpc_max_push_steering_rad", "arena_margin"}: the one physics of a run. */
    nlohmann::json physicsJson(const Scenario &scenario, const Plan &plan, const MPCParameters &mpc);

    /** \brief Runs a pipeline command under runGuarded. \e visible holds the command's own options
        (including --help and --json); the planner options (--time-limit, --assignment) are appended
        to it, and a positional "scenario" argument is accepted. Answers --help with \e visible;
        otherwise calls \e body. A bad planner option value is a usage error (exit 2). */
    int runPipelineCommand(const std::string &commandName, const std::vector<std::string> &arguments,
                           boost::program_options::options_description &visible, ScenarioArgument scenarioArgument,
                           const std::function<int(const PipelineInvocation &)> &body);

    /** \brief The value of a string option, or std::nullopt when it was not given. */
    std::optional<std::string> optionalString(const boost::program_options::variables_map &values,
                                              const std::string &name);

    /** \brief The paper's name of a shared scenario ("S4.a" for ex3), or "" for others. */
    std::string paperScenarioName(const std::string &scenarioName);

    /** \brief The block's name in the file ("task2", "block1"). */
    std::string blockName(const Scenario &scenario, int block);

    /** \brief One line per robot: "car1  block3 -> block1" or "car4  (idle)". */
    std::string describeAssignment(const Scenario &scenario, const Plan &plan, const std::string &indent);

    /** \brief {"source", "rounds" (block indices, -1 idle), "robots": [{"name", "blocks": [names]}]}. */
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

    /** \brief Opens an output file for atomic writing; a path that cannot be written is bad input
        (InputError, exit 1) rather than an internal error. */
    std::unique_ptr<AtomicFileWriter> openOutput(const std::string &path, const std::string &option);

    /** \brief A progress callback that redraws "label: done/total" on stderr (only when stderr is a
        terminal does it overwrite the line; otherwise it prints every tenth). */
    TrialProgressCallback stderrProgress(const std::string &label);
}  // namespace ompl_pushr::cli

#endif
