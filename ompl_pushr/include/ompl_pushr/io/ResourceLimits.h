#ifndef OMPL_PUSHR_IO_RESOURCE_LIMITS_H
#define OMPL_PUSHR_IO_RESOURCE_LIMITS_H

#include <cstddef>
#include <cstdint>

#include "ompl_pushr/plan/TimeLimit.h"

/** \file
    The resource policy of every reader and every `pushr` command, in one place (the README's
    "Limits and bad input" lists the same table). Inputs above a cap are refused with a message that
    names the cap, before anything of their size is allocated; nothing above a cap is attempted. The
    caps are far above every bundled and published instance (the largest: 132 kB, 100 agents, a 300 x
    300 m map) and keep any accepted input within about 1 GB of memory. */
namespace ompl_pushr::limits
{
    /** \brief Largest input file (scenario, instance, plan, MPC parameters), bytes: four times the largest
        bundled file, and room for every instance within the caps below. yaml-cpp needs about 100 bytes
        of memory per byte of text, so this keeps parsing near 50 MB and 0.3 s. */
    constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t(1) << 19;

    /** \brief Most robots of a scenario (`num_agent`) and agents of a CL-CBS or ECBS-TA instance. */
    constexpr std::size_t kMaxRobots = 1000;

    /** \brief Most blocks of a scenario (`num_task` or waypoint pairs) and goals of an ECBS-TA instance. */
    constexpr std::size_t kMaxBlocks = 1000;

    /** \brief Most robot-task pairs one ECBS-TA assignment chooses from: robots x blocks of a scenario,
        the potential goals of all agents of an ECBS-TA instance. Its min-cost assignment cannot be
        interrupted, and at this size it takes about 0.3 s. */
    constexpr std::size_t kMaxAssignmentPairs = 40000;

    /** \brief Most cells of an ECBS-TA grid (a scenario's workspace at its scale, or an instance's
        map); ECBS-TA packs cell indices into 21 bits. */
    constexpr std::size_t kMaxGridCells = std::size_t(1) << 21;

    /** \brief Most grid cells times distance tables: ECBS-TA keeps one table of the whole grid per
        task cell (2 per block) and CL-CBS one 2-D heuristic grid per robot, so (robots + 2 blocks)
        x cells may not exceed this (256 MB of ECBS-TA tables). */
    constexpr std::size_t kMaxGridWorkload = std::size_t(1) << 26;

    /** \brief Largest coordinate magnitude of a workspace bound or a map dimension, metres. */
    constexpr double kMaxCoordinate = 1e5;

    /** \brief A scenario's `scale` (ECBS-TA cells per metre and CL-CBS steps per second) lies in
        [kMinScale, kMaxScale]. */
    constexpr double kMinScale = 0.1;
    constexpr double kMaxScale = 100.0;

    /** \brief Most assignments `pushr assign --rank` enumerates (each is kept, with its cost). */
    constexpr std::size_t kMaxRankedAssignments = 100000;

    /** \brief Most simulated trials of one `pushr simulate`. */
    constexpr std::size_t kMaxTrials = 1000000;

    /** \brief Largest `--jobs`; values above the machine's hardware threads are lowered to them. */
    constexpr unsigned kMaxJobs = 1024;

    /** \brief Time limits at or above this (and infinity) mean "no limit". */
    constexpr double kUnlimitedTime = kUnlimitedSeconds;

    /** \brief Grace beyond a command's time limit for what cannot be interrupted around the search
        (parsing, the validator, writing): a command ends within limit + max(limit *
        kTimeLimitGraceFraction, kTimeLimitGraceSeconds). */
    constexpr double kTimeLimitGraceFraction = 0.10;
    constexpr double kTimeLimitGraceSeconds = 0.5;
}  // namespace ompl_pushr::limits

#endif
