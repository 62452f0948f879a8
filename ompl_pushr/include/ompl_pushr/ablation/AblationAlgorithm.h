#ifndef OMPL_PUSHR_ABLATION_ABLATION_ALGORITHM_H
#define OMPL_PUSHR_ABLATION_ABLATION_ALGORITHM_H

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <ompl/util/ClassForward.h>

#include "ompl_pushr/ablation/LocalController.h"
#include "ompl_pushr/pipeline/PushrPlannerParameters.h"
#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/scenario/Scenario.h"
#include "ompl_pushr/sim/TrialRunner.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(AblationAlgorithm);

    /** \brief How a baseline's blocks are given to the robots. */
    enum class AssignmentRule
    {
        Optimal,  ///< ECBS-TA (the paper's "optimal TA")
        Manual    ///< the paper's "manual TA" (AlgorithmContext::manualAssignment says which)
    };

    /** \brief What "manual TA" means (ManualAssignment.h). */
    enum class ManualAssignment
    {
        Median,    ///< the median of all assignments ranked by TA cost (the paper's definition)
        FileOrder  ///< the scenario file's own assignment (the original scripts' baselines)
    };

    /** \brief "median" or "file-order". */
    const char *toString(ManualAssignment rule);

    /** \brief Plans shared by the algorithms of a study (GP and GP-CA track the same plan), by scenario
        and assignment. Thread-safe. */
    class PlanCache
    {
    public:
        /** \brief The plan stored under \e key, or the one \e make returns, stored. */
        std::shared_ptr<const Plan> get(const std::string &key, const std::function<Plan()> &make);

    private:
        std::mutex mutex_;
        std::map<std::string, std::shared_ptr<const Plan>> plans_;
    };

    /** \brief What a study gives every algorithm to prepare a scenario with. */
    struct AlgorithmContext
    {
        /** \brief The planner's parameters (time limits included) for algorithms with a global plan. */
        PushrPlannerParameters planner;
        /** \brief How every trial runs (MPC parameters, actuation error, tolerances); the physics is the
            scenario's. */
        TrialOptions trial;
        /** \brief The local controller's parameters. */
        LocalControllerParameters local;
        /** \brief Simulated seconds a trial may take per assignment round, the same for every algorithm
            (the original's autotest timeout: 50 s per round, for every system it ran). 0 = no common
            budget: algorithms with a plan get its makespan plus the trial's slack, and controllers
            without one 50 s per round. */
        double timePerRound{50.0};

        /** \brief The simulated time limit of a trial for \e rounds assignment rounds (0 = the trial's
            own rule; see timePerRound). */
        double trialTimeLimit(std::size_t rounds) const
        {
            return timePerRound * static_cast<double>(std::max<std::size_t>(rounds, 1));
        }
        ManualAssignment manualAssignment{ManualAssignment::Median};
        /** \brief Shared plans; may be null (every algorithm plans for itself). */
        std::shared_ptr<PlanCache> plans;
    };

    /** \brief An algorithm ready for the trials of one scenario. */
    struct PreparedAlgorithm
    {
        /** \brief Runs one trial from given starts; null when preparing failed (every trial fails then). */
        std::shared_ptr<const TrialRunner> runner;
        /** \brief Why there is no runner. */
        std::string failure;
        /** \brief The global plan tracked, for algorithms with one. */
        std::shared_ptr<const Plan> plan;
        /** \brief Per robot, the blocks it pushes in order. */
        std::vector<std::vector<int>> blocksOfRobot;
    };

    /** \brief One algorithm of the ablation study (paper Sec. V-A): it prepares a scenario once (task
        assignment, global planning) and returns the TrialRunner its trials run on. Every algorithm runs in
        the same simulator with the same physics, contacts and metrics; only the controllers, plans and
        assignments differ. Implementations are stateless (prepare() is const and called from worker
        threads). Register a new one with AlgorithmRegistry::add(). */
    class AblationAlgorithm
    {
    public:
        virtual ~AblationAlgorithm() = default;

        /** \brief The command-line and results.csv name: lower case, e.g. "pushr", "gp-ca". */
        virtual std::string name() const = 0;

        /** \brief The paper's table label: "PuSHR", "GP-CA". */
        virtual std::string label() const = 0;

        /** \brief One line saying what it is. */
        virtual std::string description() const = 0;

        /** \brief Prepares \e scenario. Never throws for a scenario it cannot solve: the failure is reported
            in PreparedAlgorithm::failure. */
        virtual PreparedAlgorithm prepare(const Scenario &scenario, const AlgorithmContext &context) const = 0;
    };
}  // namespace ompl_pushr

#endif
