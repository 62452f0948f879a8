// pushr check: the independent judge of a plan file against its scenario (ompl_pushr/plan/PlanChecker.h).
#include <cmath>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include <limits>

#include "CommandLine.h"
#include "Commands.h"
#include "ompl_pushr/io/PlanJson.h"
#include "ompl_pushr/io/ScenarioJson.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/plan/PlanChecker.h"

namespace ompl_pushr::cli
{
    namespace
    {
        nlohmann::json violationJson(const PlanViolation &violation)
        {
            auto index = [](int value) { return value >= 0 ? nlohmann::json(value) : nlohmann::json(nullptr); };
            return {{"kind", toString(violation.kind)},
                    {"robot", index(violation.robot)},
                    {"other_robot", index(violation.otherRobot)},
                    {"time_s", std::isnan(violation.time) ? nlohmann::json(nullptr) : nlohmann::json(violation.time)},
                    {"what", violation.what},
                    {"text", violation.describe()}};
        }

        nlohmann::json reportJson(const std::string &scenarioPath, const std::string &planPath,
                                  const Scenario &scenario, const PushingPhysics &physics,
                                  const PlanValidationReport &report)
        {
            nlohmann::json counts = nlohmann::json::object();
            for (std::size_t kind = 0; kind < kPlanViolationKindCount; ++kind)
                if (report.countByKind[kind] > 0)
                    counts[toString(static_cast<PlanViolationKind>(kind))] = report.countByKind[kind];
            nlohmann::json violations = nlohmann::json::array();
            for (const PlanViolation &violation : report.details)
                violations.push_back(violationJson(violation));
            const double blockSize = scenario.blocks.empty() ? 0.1 : scenario.blocks.front().size;
            return {{"command", "check"},
                    {"scenario", scenarioPath},
                    {"plan", planPath},
                    {"valid", report.valid},
                    {"violation_count", report.violationCount},
                    {"count_by_kind", counts},
                    {"violations", violations},
                    {"min_robot_distance_m", std::isfinite(report.minRobotDistance)
                                                 ? nlohmann::json(report.minRobotDistance)
                                                 : nlohmann::json(nullptr)},
                    {"physics", toJson(physics, blockSize)}};
        }

        void printReport(const std::string &planPath, const Scenario &scenario, const PlanValidationReport &report)
        {
            if (report.valid)
            {
                std::cout << planPath << ": valid for " << scenario.name << " (" << scenario.robotCount() << " robots, "
                          << scenario.blockCount() << " blocks)\n";
                return;
            }
            std::cout << planPath << ": INVALID for " << scenario.name << ": " << report.violationCount
                      << " violation(s)";
            const char *separator = ": ";
            for (std::size_t kind = 0; kind < kPlanViolationKindCount; ++kind)
                if (report.countByKind[kind] > 0)
                {
                    std::cout << separator << report.countByKind[kind] << " "
                              << toString(static_cast<PlanViolationKind>(kind));
                    separator = ", ";
                }
            std::cout << "\n";
            for (const std::string &violation : report.violations)
                std::cout << "  " << violation << "\n";
        }
    }  // namespace

    int runCheck(const std::vector<std::string> &arguments)
    {
        CommandLine line("check",
                         "usage: pushr check SCENARIO.yaml PLAN.json [--json] [--bumper-friction MU]\n\n"
                         "Checks a plan written by `pushr plan` against its scenario, independently of the planner: "
                         "kinematics\nper phase, continuous collision of the cars' bodies and the blocks, the arena, "
                         "every push starting\nwith the block on the bumper, every block ending on its goal, the "
                         "physics it was planned for.\nExit 0 valid, 5 invalid (the first violation on stderr), 1 bad "
                         "input file, 2 bad command line,\n4 internal error");
        double bumperFriction = std::numeric_limits<double>::quiet_NaN();  // nan: the scenario's
        line.number("bumper-friction", &bumperFriction, Range<double>::aboveUpTo(0.0, 5.0),
                    "check against this bumper friction instead of the scenario's (nan: the scenario's)");
        line.flag("json", "print one JSON object instead of the summary");
        line.input("scenario", "scenario file");
        line.input("plan", "plan file");
        return runCommand(line, arguments,
                          [&]
                          {
                              const std::string scenarioPath = *line.text("scenario");
                              const std::string planPath = *line.text("plan");
                              const Scenario scenario = loadScenario(scenarioPath);
                              const Plan plan = readPlanJson(planPath);
                              PlanCheckerOptions options;
                              if (std::isfinite(bumperFriction))
                              {
                                  options.physics = scenario.physics;
                                  options.physics->contact.bumperFriction = bumperFriction;
                              }

                              const PlanValidationReport report = checkPlan(scenario, plan, options);
                              if (line.has("json"))
                                  std::cout << reportJson(scenarioPath, planPath, scenario,
                                                          options.physics ? *options.physics : scenario.physics, report)
                                                   .dump(2)
                                            << "\n";
                              else
                                  printReport(planPath, scenario, report);
                              if (report.valid)
                                  return static_cast<int>(kExitOk);
                              std::cerr << "pushr check: invalid plan: " << report.violations.front() << "\n";
                              return static_cast<int>(kExitInvalidPlan);
                          });
    }
}  // namespace ompl_pushr::cli
