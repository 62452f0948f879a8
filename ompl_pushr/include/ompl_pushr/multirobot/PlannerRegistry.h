#ifndef OMPL_PUSHR_MULTIROBOT_PLANNER_REGISTRY_H
#define OMPL_PUSHR_MULTIROBOT_PLANNER_REGISTRY_H

#include <map>
#include <string>
#include <vector>

#include <ompl/base/Goal.h>
#include <ompl/base/Planner.h>

namespace ompl_pushr
{
    /** \brief A planner allocatePlanner() knows. */
    struct PlannerInfo
    {
        /** \brief The name allocatePlanner() takes: "CLCBS", "Prioritized", "RRTConnect", ... */
        std::string name;
        /** \brief Whether it needs a MultiRobotStateSpace (MultiRobotSetup); OMPL's planners run on any space. */
        bool multiRobot;
        /** \brief One line: what it is. */
        std::string summary;
    };

    /** \brief Every planner of the registry: ours (CLCBS, Prioritized), then OMPL 1.5.2's geometric planners
        that are built from a space information alone, in alphabetical order. */
    const std::vector<PlannerInfo> &registeredPlanners();

    /** \brief The names of registeredPlanners(), in the same order. */
    std::vector<std::string> plannerNames();

    /** \brief The registry's spelling of \e name, or "" if it knows no such planner. Case does not matter,
        the prefixes "geometric::" (MoveIt's planner_configs) and "geometric_" (OMPL's Benchmark logs) are
        accepted, and "pp" means Prioritized. */
    std::string canonicalPlannerName(const std::string &name);

    /** \brief A new planner \e name on \e si, as ompl_app and MoveIt pick planners by name. Throws
        ompl::Exception for an unknown name (the message lists the known ones) and when CLCBS or
        Prioritized is asked for on a space that is not a MultiRobotStateSpace. It does not judge whether
        the planner's paths will be valid on \e si: see plannerRefusal(). */
    ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /** \brief allocatePlanner(), then sets the planner's declared parameters (ompl::base::ParamSet names,
        values as strings: MoveIt's planner_configs convention). Throws ompl::Exception naming the first
        parameter the planner does not declare or whose value it rejects. */
    ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                           const std::map<std::string, std::string> &parameters);

    /** \brief Why \e planner cannot be trusted to return valid paths on its space information in time, with
        what to use instead; empty when it can. Found by running every registered planner on forward-only cars
        (tests/multirobot/stock_planners_test.cpp, and a single forward-only car: 5 runs each):

        - on a space whose motions are not reversible (Dubins curves of a car that may not reverse), OMPL's
          roadmap planners (PRM, PRMstar, LazyPRM, LazyPRMstar, SPARS, SPARStwo) drive roadmap edges backwards;
          BKPIECE1, LBKPIECE1, SBL, pSBL, BiEST, BiRLRT and BFMT join their two trees with a motion checked
          from the wrong end; RRTsharp and RRTXstatic rewire with reversed motions: all of them return
          "solutions" that fail PathGeometric::check(). LBTRRT and LazyLBTRRT abort the process (an assertion
          in OMPL's DynamicSSSP);
        - on a space that is not metric, FMT overruns its time limit (by 20 times on three cars);
        - with \e goal given, a planner that does not recognise its type (pSBL needs a GoalState).

        MultiRobotSetup::setup() and the benchmark programs refuse such planners with this message. */
    std::string plannerRefusal(const ompl::base::Planner &planner, const ompl::base::Goal *goal = nullptr);
}  // namespace ompl_pushr

#endif
