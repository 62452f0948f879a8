#ifndef OMPL_PUSHR_IO_PLAN_SVG_H
#define OMPL_PUSHR_IO_PLAN_SVG_H

#include <string>
#include <vector>

#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief Drawing options of renderPlanSvg(). */
    struct PlanSvgOptions
    {
        double pixelsPerMetre{100.0};
        /** \brief Space drawn around the workspace, metres (goals put car bodies beyond its edge). */
        double marginMetres{0.6};
        /** \brief The heading line; empty = scenario name, status and makespan. */
        std::string title;
    };

    /** \brief What a simulated trial actually did, to draw over the plan: per robot and per block the
        sampled poses (rear axle and block centre). */
    struct ExecutedTraces
    {
        std::vector<std::vector<Pose2>> robots;
        std::vector<std::vector<Pose2>> blocks;
    };

    /** \brief The plan as an SVG picture in the style of the paper's Fig. 5-6: the workspace, static
        obstacles, blocks (start squares, goal circles, in the colour of the robot that pushes them),
        each robot's planned path in its colour with the phase as line style (approach dashed, push
        solid and thick, back-off dotted), the start poses as car outlines, and, if given, the executed
        traces of a trial as thin lines with the final poses. */
    std::string renderPlanSvg(const Scenario &scenario, const Plan &plan, const ExecutedTraces *executed = nullptr,
                              const PlanSvgOptions &options = {});

    /** \brief Writes renderPlanSvg() through AtomicFileWriter (no partial file on failure). */
    void writePlanSvg(const std::string &path, const Scenario &scenario, const Plan &plan,
                      const ExecutedTraces *executed = nullptr, const PlanSvgOptions &options = {});
}  // namespace ompl_pushr

#endif
