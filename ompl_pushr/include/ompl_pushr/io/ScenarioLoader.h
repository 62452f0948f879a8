#ifndef OMPL_PUSHR_IO_SCENARIO_LOADER_H
#define OMPL_PUSHR_IO_SCENARIO_LOADER_H

#include <string>
#include <vector>

#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief Reads a PuSHR scenario file (YAML); see loadScenario() for what is accepted. Throws
        InputError naming the file if it cannot be read or is not a valid scenario. */
    Scenario loadScenario(const std::string &path, std::vector<std::string> *warnings = nullptr);

    /** \brief Parses the text of a PuSHR scenario. \e sourceName is used in messages and, through its
        stem, as the scenario name.

        Both formats of the original (docs/original-pushr.md §2) are recognised by the shape of the first car:
        - format A: `carK: {start: [x, y, yaw], waypoints: [[block start], [block goal], ...]}`; car K
          pushes the blocks whose start/goal pairs are its waypoints, in order, so the scenario carries a
          given assignment. `num_waypoint` (optional) is 2 per block pushed by each car.
        - format B: `carK: [x, y, yaw]` and `taskJ: [[block start], [block goal]]` with `num_task`; no
          assignment is given (ECBS-TA computes one).
        Header keys: `num_agent`, `scale`, `minx`, `miny`, `maxx`, `maxy` (required), `randomness:
        [dx, dy, dyaw]` (default zeros), `num_waypoint` (optional).

        Extensions of ours (the original files have neither):
        - `block_size: s` — side of every block in metres (default 0.1);
        - `obstacles: [{box: [x, y, yaw, length, width]}, {circle: [x, y, radius]}]` — static obstacles.

        Cars and tasks numbered beyond `num_agent` / `num_task` are ignored, as in the original; they,
        unknown keys and suspicious values are reported in \e warnings. Yaws are normalised to
        [-pi, pi). Every violation (syntax, missing or mistyped key, NaN/inf, poses outside the bounds,
        overlapping blocks, ...) throws InputError with the key path, e.g. `car2.waypoints[1][0]`. */
    Scenario parseScenario(const std::string &yamlText, const std::string &sourceName,
                           std::vector<std::string> *warnings = nullptr);

    /** \brief Why the planners' grids over \e bounds with cells of \e cellSize metres would exceed the
        limits of io/ResourceLimits.h for \e robots robots and \e blocks blocks (kMaxGridCells, and
        kMaxGridWorkload for the tables kept per robot and task cell): one line, or "" if they fit. The
        loader checks this at the scenario's own scale; a command that takes another cell size (pushr
        assign --cell-size) checks it again. */
    std::string gridLimitProblem(const WorkspaceBounds &bounds, double cellSize, std::size_t robots,
                                 std::size_t blocks);
}  // namespace ompl_pushr

#endif
