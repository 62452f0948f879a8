#ifndef OMPL_PUSHR_IO_ECBS_TA_FORMAT_H
#define OMPL_PUSHR_IO_ECBS_TA_FORMAT_H

#include <string>
#include <vector>

#include "ompl_pushr/assignment/TaskAssignmentProblem.h"

namespace ompl_pushr
{
    /** \brief One agent of an ECBS-TA instance. */
    struct EcbsTaAgent
    {
        std::string name;
        GridCell start;
        std::vector<GridCell> potentialGoals;  ///< the goals this agent may take
    };

    /** \brief An instance in the YAML format of libMultiRobotPlanning's ecbs_ta example (the files in
        benchmarks/data/ecbs_ta/):
        \code
        map: {dimensions: [W, H], obstacles: [[x, y], ...]}
        agents: [{name: agent0, start: [x, y], potentialGoals: [[x, y], ...]}, ...]
        \endcode
        Each distinct potential goal is one task that at most one agent takes. A plain ECBS instance's
        `goal: [x, y]` is read as a single potential goal. */
    struct EcbsTaInstance
    {
        std::string name;        ///< file stem
        std::string sourcePath;  ///< for messages
        int width{0};
        int height{0};
        std::vector<GridCell> obstacles;
        std::vector<EcbsTaAgent> agents;

        /** \brief The distinct goals in order of first appearance (agent by agent): the task list. */
        std::vector<GridCell> goals() const;

        /** \brief The grid problem: one single-cell task per goal, eligibility from potentialGoals;
            \e goalWaitsFree selects the original library's objective (TaskAssignmentProblem). */
        TaskAssignmentProblem toProblem(bool goalWaitsFree = false) const;
    };

    /** \brief Reads an ECBS-TA instance. Throws InputError naming the file and key on any problem:
        unreadable file, bad YAML, missing or unknown keys, non-integer coordinates, starts or goals
        outside the map, an agent without goals. Obstacles may repeat; starts may not. */
    EcbsTaInstance loadEcbsTaInstance(const std::string &path);

    /** \brief As loadEcbsTaInstance, from text; \e sourceName is used in messages and as the name. */
    EcbsTaInstance parseEcbsTaInstance(const std::string &yamlText, const std::string &sourceName);

    /** \brief True if the YAML text is a mapping with top-level keys `map` and `agents` (how the CLI
        tells an ECBS-TA instance from a PuSHR scenario). Never throws. */
    bool looksLikeEcbsTaInstance(const std::string &yamlText);

    /** \brief The original's output schema: `statistics: {cost, makespan, runtime, highLevelExpanded,
        lowLevelExpanded, numTaskAssignments}` and `schedule: {agentK: [{x, y, t}, ...]}` with agents
        numbered from 0 in input order. Our `t` is the time step (which equals the original's g-score,
        since every step costs one here). Only meaningful for a solved solution. */
    std::string formatEcbsTaOutput(const TaskAssignmentSolution &solution);

    /** \brief Writes formatEcbsTaOutput atomically (no partial file on failure). */
    void writeEcbsTaOutput(const std::string &path, const TaskAssignmentSolution &solution);
}  // namespace ompl_pushr

#endif
