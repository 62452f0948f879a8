#include "BenchmarkProblems.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>

#include <ompl/util/Exception.h>

#include "ompl_pushr/io/ClcbsInstanceFormat.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"

namespace fs = std::filesystem;

namespace ompl_pushr::benchmark
{
    namespace
    {
        /** The pipeline's search profile of a segment: back-off approaches may reverse. */
        CLCBSParameters searchProfile(const MultiRobotProblem &problem, const PushrPlannerParameters &parameters)
        {
            const bool reverse = std::any_of(problem.robots.begin(), problem.robots.end(),
                                             [](const RobotModel &robot) { return robot.allowReverse; });
            return reverse ? parameters.clcbsBackOff : parameters.clcbs;
        }
    }  // namespace

    bool robotMoves(const MultiRobotProblem &problem, std::size_t robot)
    {
        return distanceXY(problem.starts[robot], problem.goals[robot]) > problem.goalPositionTolerance ||
               std::fabs(angleDifference(problem.starts[robot].yaw, problem.goals[robot].yaw)) >
                   problem.goalYawTolerance;
    }

    std::vector<BenchmarkProblem> scenarioPhaseProblems(const Scenario &scenario)
    {
        const PushrPlanner planner;
        const Plan plan = planner.plan(scenario);
        std::vector<BenchmarkProblem> problems;
        for (const PlanSegment &segment : plan.segments)
        {
            const bool approach = segment.kind == SegmentKind::Approach;
            if ((!approach && segment.kind != SegmentKind::Push) || segment.planner != "CL-CBS")
                continue;
            BenchmarkProblem problem;
            problem.phase = approach ? "approach" : "push";
            problem.name = scenario.name + "_round" + std::to_string(segment.round + 1) + "_" + problem.phase;
            problem.source = scenario.sourcePath;
            problem.problem = segment.problem;
            problem.search = searchProfile(segment.problem, planner.parameters());
            problem.carried.assign(segment.problem.robotCount(), std::nullopt);
            for (std::size_t i = 0; !approach && i < problem.carried.size(); ++i)
                if (const int block = plan.rounds.at(segment.round).at(i);
                    block >= 0 && static_cast<std::size_t>(block) < scenario.blockCount())
                    problem.carried[i] = OrientedBox::square(scenario.blocks[block].start, scenario.blocks[block].size);
            problems.push_back(std::move(problem));
        }
        if (problems.empty())
            throw ompl::Exception(scenario.sourcePath + ": PushrPlanner planned no approach or push segment (" +
                                  toString(plan.status) + ": " + plan.message + ")");
        return problems;
    }

    std::vector<BenchmarkProblem> singleRobotProblems(const BenchmarkProblem &joint)
    {
        const MultiRobotProblem &problem = joint.problem;
        std::vector<BenchmarkProblem> problems;
        for (std::size_t i = 0; i < problem.robotCount(); ++i)
        {
            if (!robotMoves(problem, i))
                continue;
            BenchmarkProblem solo = joint;
            solo.name = joint.name + "_robot" + std::to_string(i + 1);
            solo.problem.robots = {problem.robots[i]};
            solo.problem.starts = {problem.starts[i]};
            solo.problem.goals = {problem.goals[i]};
            for (std::size_t k = 0; k < problem.robotCount(); ++k)
            {
                if (k == i)
                    continue;
                if (!robotMoves(problem, k))
                    solo.problem.environment.boxObstacles.push_back(problem.robots[k].footprint.at(problem.starts[k]));
                else if (k < joint.carried.size() && joint.carried[k])
                    solo.problem.environment.boxObstacles.push_back(*joint.carried[k]);
            }
            solo.carried = {i < joint.carried.size() ? joint.carried[i] : std::nullopt};
            problems.push_back(std::move(solo));
        }
        return problems;
    }

    std::vector<BenchmarkProblem> clcbsInstanceProblems(const std::string &folder, const std::string &filter)
    {
        const std::regex pattern(filter);
        std::vector<std::string> paths;
        for (const auto &entry : fs::recursive_directory_iterator(folder))
            if (entry.is_regular_file() && entry.path().extension() == ".yaml" &&
                std::regex_search(fs::relative(entry.path(), folder).string(), pattern))
                paths.push_back(entry.path().string());
        std::sort(paths.begin(), paths.end());
        std::vector<BenchmarkProblem> problems;
        for (const std::string &path : paths)
        {
            const ClcbsInstance instance = readClcbsInstance(path);
            BenchmarkProblem problem;
            problem.name = fs::path(path).stem().string();
            problem.source = path;
            problem.phase = "clcbs-instance";
            problem.problem = instance.problem;
            problem.search = instance.parameters;
            problems.push_back(std::move(problem));
        }
        return problems;
    }
}  // namespace ompl_pushr::benchmark
