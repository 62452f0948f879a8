#ifndef OMPL_PUSHR_ABLATION_ABLATION_STUDY_H
#define OMPL_PUSHR_ABLATION_ABLATION_STUDY_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ompl_pushr/ablation/AblationAlgorithm.h"
#include "ompl_pushr/pipeline/MonteCarloTrials.h"

namespace ompl_pushr
{
    /** \brief How an ablation study runs (paper Sec. V-A). */
    struct AblationOptions
    {
        std::size_t trials{100};  ///< per scenario and algorithm
        std::uint64_t seed{1};
        /** \brief Worker threads for the preparations and the trials; 0 = one per hardware thread. */
        unsigned jobs{1};
        /** \brief Start perturbation radius, metres, uniform over the disc (the paper's 0.05 m). */
        double perturbRadius{0.05};
        /** \brief This run's slice (0-based) of shardCount: trial unit u (scenario-major, then algorithm,
            then trial index) belongs to slice u mod shardCount. */
        std::size_t shardIndex{0};
        std::size_t shardCount{1};
        AlgorithmContext context;
        /** \brief Progress lines (from worker threads, one at a time). */
        std::function<void(const std::string &)> log;
    };

    /** \brief One trial of a study, as recorded (and merged across shards). */
    struct AblationTrial
    {
        std::string scenario;   ///< Scenario::name
        std::string algorithm;  ///< AblationAlgorithm::name()
        std::size_t trial{0};
        std::uint64_t seed{0};
        bool success{false};
        bool collision{false};
        bool timeout{false};
        /** \brief The trial threw, or the algorithm could not be prepared: a failure of this trial only. */
        bool crashed{false};
        double makespan{std::numeric_limits<double>::quiet_NaN()};
        double minDistance{std::numeric_limits<double>::infinity()};
        double worstBlockError{0.0};
        std::string message;
    };

    /** \brief The figures of one scenario and algorithm. */
    struct AblationCell
    {
        std::string scenario;
        std::string algorithm;
        MonteCarloSummary summary;
        std::size_t crashes{0};
    };

    /** \brief What runAblation() returns. */
    struct AblationRun
    {
        /** \brief The trials of this shard, ordered by unit (scenario, algorithm, trial). */
        std::vector<AblationTrial> trials;
        /** \brief The preparations, by (scenario, algorithm). */
        std::map<std::pair<std::string, std::string>, PreparedAlgorithm> prepared;
        double runtime{0.0};  ///< wall-clock seconds
    };

    /** \brief The seed of the start perturbation of trial \e trial of \e scenario: the same for every
        algorithm, so that all see the same 100 perturbed starts (the paper's design). */
    std::uint64_t ablationPerturbationSeed(std::uint64_t seed, const std::string &scenario, std::size_t trial);

    /** \brief The seed of one trial (its actuation noise): a function of the study seed, the scenario, the
        algorithm and the trial index only, so results do not depend on jobs or shards. */
    std::uint64_t ablationTrialSeed(std::uint64_t seed, const std::string &scenario, const std::string &algorithm,
                                    std::size_t trial);

    /** \brief Runs every algorithm on every scenario (this shard's trials of them): each algorithm prepares
        each scenario once, then every trial starts from the scenario's starts perturbed within
        perturbRadius. A trial that throws, or whose algorithm could not prepare, is a failed trial; the
        study goes on. Throws std::invalid_argument on unusable options (shard, duplicate names). */
    AblationRun runAblation(const std::vector<Scenario> &scenarios, const std::vector<AblationAlgorithmPtr> &algorithms,
                            const AblationOptions &options);

    /** \brief The figures per scenario and algorithm (scenario-major, in the given orders), aggregated in
        trial order: success rate over all trials, makespan and minimum distance as mean and sample
        standard deviation over the successful ones (summarizeTrials()). */
    std::vector<AblationCell> summarizeAblation(const std::vector<AblationTrial> &trials,
                                                const std::vector<std::string> &scenarios,
                                                const std::vector<std::string> &algorithms);

    /** \brief One assignment of a scenario with its TA cost and the makespan CL-CBS plans for it (the
        paper's Fig. 7). */
    struct AssignmentMakespan
    {
        std::size_t rank{0};                                        ///< 0 = the cheapest by TA cost (rankAssignments())
        double cost{0.0};                                           ///< TA cost (grid steps)
        double makespan{std::numeric_limits<double>::quiet_NaN()};  ///< s; NaN when planning failed
        std::vector<std::vector<int>> blocksOfRobot;
    };

    /** \brief Every assignment of \e scenario (rankAssignments()), each planned by PushrPlanner with
        \e planner's parameters as the given assignment, on up to \e jobs threads. Throws
        std::invalid_argument if the scenario cannot be ranked. */
    std::vector<AssignmentMakespan> assignmentMakespans(const Scenario &scenario, const PushrPlannerParameters &planner,
                                                        unsigned jobs);
}  // namespace ompl_pushr

#endif
