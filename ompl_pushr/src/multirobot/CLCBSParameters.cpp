#include "ompl_pushr/multirobot/CLCBSParameters.h"

#include <cmath>

namespace ompl_pushr
{
    CLCBSParameters CLCBSParameters::pushr()
    {
        return {};
    }

    CLCBSParameters CLCBSParameters::originalBenchmark()
    {
        CLCBSParameters parameters;
        parameters.penaltyTurning = 1.5;
        parameters.penaltyHardTurning = 1.0;
        parameters.penaltyReversing = 2.0;
        parameters.penaltyDirectionChange = 2.0;
        parameters.constraintSteps = 2;
        parameters.batchSize = 10;
        parameters.heuristicWeight = 1.5;
        // Measured on CSDO's benchmark (benchmarks/clcbs_suite/README.md): the priority-based search
        // resolves doors where the constraint tree stalls; after 10 expansions it solves the same 342
        // of 350 as after 50 in three quarters of the time, and CL-CBS's suite is unchanged.
        parameters.priorityAfterExpansions = 10;
        return parameters;
    }

    std::string CLCBSParameters::validate() const
    {
        auto finiteAtLeast = [](double value, double least) { return std::isfinite(value) && value >= least; };
        if (!finiteAtLeast(heuristicWeight, 0.0))
            return "heuristic weight must be finite and non-negative";
        if (!(penaltyTurning > 0.0 && penaltyHardTurning > 0.0 && penaltyReversing > 0.0 &&
              penaltyDirectionChange > 0.0) ||
            !std::isfinite(penaltyTurning * penaltyHardTurning * penaltyReversing * penaltyDirectionChange))
            return "penalties must be positive and finite";
        if (!finiteAtLeast(footprintInflation, 0.0))
            return "footprint inflation must be finite and non-negative";
        if (!finiteAtLeast(analyticExpansionFactor, 0.0))
            return "analytic expansion factor must be finite and non-negative";
        if (!(steeringHeuristicRange > 0.0))
            return "steering heuristic range must be positive (infinity = everywhere)";
        if (!finiteAtLeast(closedSetXYResolution, 0.0) || !finiteAtLeast(closedSetYawResolution, 0.0))
            return "closed-set resolutions must be finite and non-negative";
        if (!finiteAtLeast(sweepTolerance, 0.0))
            return "sweep tolerance must be finite and non-negative";
        if (lowLevelNodeLimit == 0)
            return "low-level node limit must be positive";
        if (!(memoryLimitMB > 0.0))
            return "memory limit must be positive";
        if (priorityNodeBudget == 0)
            return "priority node budget must be positive";
        if (terminationCheckInterval == 0)
            return "termination check interval must be positive";
        return {};
    }
}  // namespace ompl_pushr
