#include "ompl_pushr/multirobot/PlannerRegistry.h"

#include <algorithm>
#include <cctype>
#include <functional>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sbl/pSBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/multirobot/CLCBS.h"
#include "ompl_pushr/multirobot/PrioritizedPlanner.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_pushr
{
    namespace
    {
        struct Entry
        {
            PlannerInfo info;
            ob::PlannerAllocator allocate;
        };

        template <typename PlannerType>
        Entry entry(const char *name, bool multiRobot, const char *summary)
        {
            return {{name, multiRobot, summary},
                    [](const ob::SpaceInformationPtr &si) { return std::make_shared<PlannerType>(si); }};
        }

        const std::vector<Entry> &entries()
        {
            static const std::vector<Entry> table = {
                entry<CLCBS>("CLCBS", true, "Car-Like Conflict-Based Search (ours; batch_size > 0 plans in groups)"),
                entry<PrioritizedPlanner>("Prioritized", true, "prioritized planning on CL-CBS's low level (ours)"),
                entry<og::ABITstar>("ABITstar", false, "Advanced Batch Informed Trees"),
                entry<og::AITstar>("AITstar", false, "Adaptively Informed Trees"),
                entry<og::BFMT>("BFMT", false, "bidirectional Fast Marching Tree"),
                entry<og::BiEST>("BiEST", false, "bidirectional Expansive Space Trees"),
                entry<og::BiRLRT>("BiRLRT", false, "bidirectional Range-Limited Random Tree"),
                entry<og::BiTRRT>("BiTRRT", false, "bidirectional Transition-based RRT"),
                entry<og::BITstar>("BITstar", false, "Batch Informed Trees"),
                entry<og::BKPIECE1>("BKPIECE1", false, "bidirectional KPIECE"),
                entry<og::EST>("EST", false, "Expansive Space Trees"),
                entry<og::FMT>("FMT", false, "Fast Marching Tree"),
                entry<og::InformedRRTstar>("InformedRRTstar", false, "Informed RRT*"),
                entry<og::KPIECE1>("KPIECE1", false,
                                   "Kinodynamic motion Planning by Interior-Exterior Cell Exploration"),
                entry<og::LazyLBTRRT>("LazyLBTRRT", false, "lazy Lower-Bound Tree RRT"),
                entry<og::LazyPRM>("LazyPRM", false, "lazy Probabilistic RoadMap"),
                entry<og::LazyPRMstar>("LazyPRMstar", false, "lazy PRM*"),
                entry<og::LazyRRT>("LazyRRT", false, "lazy RRT"),
                entry<og::LBKPIECE1>("LBKPIECE1", false, "lazy bidirectional KPIECE"),
                entry<og::LBTRRT>("LBTRRT", false, "Lower-Bound Tree RRT"),
                entry<og::PDST>("PDST", false, "Path-Directed Subdivision Tree"),
                entry<og::PRM>("PRM", false, "Probabilistic RoadMap"),
                entry<og::PRMstar>("PRMstar", false, "PRM*"),
                entry<og::ProjEST>("ProjEST", false, "EST with a projection"),
                entry<og::pRRT>("pRRT", false, "parallel RRT"),
                entry<og::pSBL>("pSBL", false, "parallel SBL"),
                entry<og::RLRT>("RLRT", false, "Range-Limited Random Tree"),
                entry<og::RRT>("RRT", false, "Rapidly-exploring Random Tree"),
                entry<og::RRTConnect>("RRTConnect", false, "bidirectional RRT"),
                entry<og::RRTsharp>("RRTsharp", false, "RRT#"),
                entry<og::RRTstar>("RRTstar", false, "RRT*"),
                entry<og::RRTXstatic>("RRTXstatic", false, "RRTX for static environments"),
                entry<og::SBL>("SBL", false, "Single-query Bidirectional Lazy PRM"),
                entry<og::SORRTstar>("SORRTstar", false, "Sorted Informed RRT*"),
                entry<og::SPARS>("SPARS", false, "SPArse Roadmap Spanner"),
                entry<og::SPARStwo>("SPARStwo", false, "SPARS2"),
                entry<og::SST>("SST", false, "Stable Sparse RRT"),
                entry<og::STRIDE>("STRIDE", false, "Search Tree with Resolution Independent Density Estimation"),
                entry<og::TRRT>("TRRT", false, "Transition-based RRT"),
            };
            return table;
        }

        std::string lowerCase(std::string text)
        {
            std::transform(text.begin(), text.end(), text.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return text;
        }

        std::string withoutPrefix(const std::string &name)
        {
            for (const char *prefix : {"geometric::", "geometric_"})
                if (lowerCase(name.substr(0, std::char_traits<char>::length(prefix))) == prefix)
                    return name.substr(std::char_traits<char>::length(prefix));
            return name;
        }

        const Entry *find(const std::string &name)
        {
            const std::string key = lowerCase(withoutPrefix(name));
            const std::string wanted = key == "pp" ? "prioritized" : key;
            for (const Entry &candidate : entries())
                if (lowerCase(candidate.info.name) == wanted)
                    return &candidate;
            return nullptr;
        }

        std::string joinedNames()
        {
            std::string names;
            for (const Entry &known : entries())
                names += (names.empty() ? "" : ", ") + known.info.name;
            return names;
        }

        template <typename... PlannerTypes>
        bool isOneOf(const ob::Planner &planner)
        {
            return (... || (dynamic_cast<const PlannerTypes *>(&planner) != nullptr));
        }

        /** Why \e planner returns invalid paths, aborts or overruns its time limit on a space whose motions are
            not reversible (found by running each on forward-only cars; tests/multirobot/stock_planners_test.cpp). */
        std::string asymmetryProblem(const ob::Planner &planner)
        {
            if (isOneOf<og::PRM, og::LazyPRM, og::SPARS, og::SPARStwo>(planner))  // with PRMstar, LazyPRMstar
                return "builds an undirected roadmap: each motion is checked in one direction and driven in both";
            if (isOneOf<og::BKPIECE1, og::LBKPIECE1, og::SBL, og::pSBL, og::BiEST, og::BiRLRT, og::BFMT>(planner))
                return "joins its start and goal trees with a motion checked from the wrong end";
            if (isOneOf<og::RRTXstatic>(planner))  // with RRTsharp
                return "rewires its tree with motions checked in the opposite direction";
            if (isOneOf<og::LBTRRT, og::LazyLBTRRT>(planner))
                return "keeps an undirected lower-bound graph, whose update aborts the process on asymmetric costs "
                       "(an assertion in OMPL's DynamicSSSP)";
            return "";
        }

        /** Why \e planner overruns its time limit on a space that is not metric. */
        std::string nonMetricProblem(const ob::Planner &planner)
        {
            if (isOneOf<og::FMT>(planner))
                return "sorts every sample by distance at each expansion (OMPL's nearest-neighbour structure for "
                       "non-metric spaces has no fast k-nearest query) without checking the termination condition "
                       "in between, and overruns a 2 s limit by 20 times on three cars";
            return "";
        }
    }  // namespace

    const std::vector<PlannerInfo> &registeredPlanners()
    {
        static const std::vector<PlannerInfo> infos = []
        {
            std::vector<PlannerInfo> list;
            for (const Entry &known : entries())
                list.push_back(known.info);
            return list;
        }();
        return infos;
    }

    std::vector<std::string> plannerNames()
    {
        std::vector<std::string> names;
        for (const Entry &known : entries())
            names.push_back(known.info.name);
        return names;
    }

    std::string canonicalPlannerName(const std::string &name)
    {
        const Entry *known = find(name);
        return known != nullptr ? known->info.name : "";
    }

    ob::PlannerPtr allocatePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        const Entry *known = find(name);
        if (known == nullptr)
            throw ompl::Exception("allocatePlanner", "unknown planner '" + name + "'; known: " + joinedNames());
        return known->allocate(si);
    }

    ob::PlannerPtr allocatePlanner(const std::string &name, const ob::SpaceInformationPtr &si,
                                   const std::map<std::string, std::string> &parameters)
    {
        ob::PlannerPtr planner = allocatePlanner(name, si);
        for (const auto &[key, value] : parameters)
        {
            if (!planner->params().hasParam(key))
                throw ompl::Exception("allocatePlanner", planner->getName() + " has no parameter '" + key + "'");
            if (!planner->params().setParam(key, value))
                throw ompl::Exception("allocatePlanner", planner->getName() + ": parameter '" + key +
                                                             "' rejects the value '" + value + "'");
        }
        return planner;
    }

    std::string plannerRefusal(const ob::Planner &planner, const ob::Goal *goal)
    {
        const ob::StateSpacePtr &space = planner.getSpaceInformation()->getStateSpace();
        const std::string instead =
            "use a directed planner instead (RRTConnect, RRT, RRTstar, BITstar, KPIECE1, EST, "
            "SST; CLCBS or Prioritized on a MultiRobotSetup)";
        if (!space->hasSymmetricInterpolate() || !space->hasSymmetricDistance())
        {
            const std::string problem = asymmetryProblem(planner);
            if (!problem.empty())
                return planner.getName() + " " + problem + ", but the motions of " + space->getName() +
                       " are not reversible (a car that may not reverse drives Dubins curves), so its paths would "
                       "not be valid; " +
                       instead + ", or allow reverse";
        }
        if (!space->isMetricSpace())
        {
            const std::string problem = nonMetricProblem(planner);
            if (!problem.empty())
                return planner.getName() + " " + problem + ", and " + space->getName() + " is not a metric space; " +
                       instead;
        }
        if (goal != nullptr && !goal->hasType(planner.getSpecs().recognizedGoal))
            return planner.getName() + " needs a goal of another type than this problem's (OMPL goal type " +
                   std::to_string(planner.getSpecs().recognizedGoal) + "; MultiRobotGoal is a sampleable region); " +
                   instead;
        return "";
    }
}  // namespace ompl_pushr
