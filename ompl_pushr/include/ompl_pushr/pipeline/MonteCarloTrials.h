#ifndef OMPL_PUSHR_PIPELINE_MONTE_CARLO_TRIALS_H
#define OMPL_PUSHR_PIPELINE_MONTE_CARLO_TRIALS_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/scenario/Scenario.h"
#include "ompl_pushr/sim/TrialRunner.h"

namespace ompl_pushr
{
    /** \brief Called after each finished trial with the number finished and the total (from worker threads,
        one call at a time). */
    using TrialProgressCallback = std::function<void(std::size_t finished, std::size_t total)>;

    /** \brief A Monte-Carlo study of one plan, as the paper's Sec. V-A: \e trials runs of the simulator,
        each with every robot's start perturbed uniformly within a disc of \e perturbRadius. */
    struct MonteCarloOptions
    {
        std::size_t trials{100};
        /** \brief Trial k draws its perturbation and actuation noise from a seed derived from (seed, k), so
            the results do not depend on \e jobs. */
        std::uint64_t seed{1};
        /** \brief Worker threads (std::thread); 0 = one per hardware thread. */
        unsigned jobs{1};
        /** \brief Start perturbation radius, metres (the paper's 0.05 m), uniform over the disc. */
        double perturbRadius{0.05};
        /** \brief Start yaw perturbation, uniform in +-perturbYaw radians (the paper perturbs positions only). */
        double perturbYaw{0.0};
        /** \brief How each trial is run: simulator, MPC parameters, actuation error, time limit. */
        TrialOptions trial;
        /** \brief Keep the trace (poses at every control period) of this trial; -1 keeps none. */
        long traceTrial{-1};
        /** \brief Keep every trial (starts and metrics) in MonteCarloSummary::results. Off, the study only
            aggregates as it goes (the traced trial is still kept, in MonteCarloSummary::traced), so its
            memory does not grow with the number of trials. */
        bool keepResults{true};
        TrialProgressCallback progress;
    };

    /** \brief One trial of a study. */
    struct MonteCarloTrial
    {
        std::size_t index{0};
        std::uint64_t seed{0};
        std::vector<Pose2> starts;  ///< the perturbed starts it ran from
        TrialMetrics metrics;
    };

    /** \brief The paper's figures of a study (Tables I-III): success rate over all trials; makespan and
        minimum distance as mean and sample standard deviation over the successful trials (NaN without any). */
    struct MonteCarloSummary
    {
        std::size_t trials{0};
        std::size_t successes{0};
        std::size_t collisions{0};
        std::size_t timeouts{0};
        double successRate{0.0};
        double makespanMean{std::numeric_limits<double>::quiet_NaN()};
        double makespanStd{std::numeric_limits<double>::quiet_NaN()};
        double minDistanceMean{std::numeric_limits<double>::quiet_NaN()};
        double minDistanceStd{std::numeric_limits<double>::quiet_NaN()};
        /** \brief Largest final block error over all trials, metres. */
        double worstBlockError{0.0};
        /** \brief Wall-clock seconds of the study. */
        double runtime{0.0};
        /** \brief Every trial, by index (empty unless MonteCarloOptions::keepResults). */
        std::vector<MonteCarloTrial> results;
        /** \brief The trial MonteCarloOptions::traceTrial names, with its trace. */
        std::optional<MonteCarloTrial> traced;
    };

    /** \brief The seed of trial \e index of a study seeded with \e seed (SplitMix64 of the pair). */
    std::uint64_t trialSeed(std::uint64_t seed, std::size_t index);

    /** \brief Runs the study on a solved plan of \e scenario with the MPC engineer's TrialRunner, in
        parallel (with fewer threads than asked, or none, if the system cannot start them). Trials run in
        chunks whose results are aggregated in trial order, so the figures do not depend on \e jobs and
        memory stays bounded without keepResults. Throws std::invalid_argument if the plan does not fit
        the scenario. */
    MonteCarloSummary runTrials(const Plan &plan, const Scenario &scenario, const MonteCarloOptions &options);

    /** \brief The aggregate figures of a set of trials (what runTrials() returns, recomputed). */
    MonteCarloSummary summarizeTrials(std::vector<MonteCarloTrial> results);
}  // namespace ompl_pushr

#endif
