#ifndef OMPL_PUSHR_APPS_PUSHR_PIPELINE_SUPPORT_H
#define OMPL_PUSHR_APPS_PUSHR_PIPELINE_SUPPORT_H

#include <memory>
#include <string>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/PlanSvg.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "ompl_pushr/pipeline/MonteCarloTrials.h"
#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/scenario/Scenario.h"

// What `pushr plan`, `pushr simulate` and `pushr run` share: planner options, and how a plan and
// a set of trials are described to the user.
namespace ompl_pushr::cli
{
    /** \brief Adds --time-limit and --assignment. */
    void addPlannerOptions(boost::program_options::options_description &options);

    /** \brief The paper's parameters with the planner options of the command line applied; throws
        boost::program_options::error on a bad value. */
    PushrPlannerParameters plannerParameters(const boost::program_options::variables_map &values);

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
