#include "ompl_pushr/plan/Trajectory.h"

namespace ompl_pushr
{
    const char *toString(Direction direction)
    {
        switch (direction)
        {
            case Direction::Forward:
                return "forward";
            case Direction::Reverse:
                return "reverse";
            case Direction::Stopped:
                return "stopped";
        }
        return "unknown";
    }

    const char *toString(Phase phase)
    {
        switch (phase)
        {
            case Phase::Approach:
                return "approach";
            case Phase::Push:
                return "push";
            case Phase::BackOff:
                return "backoff";
            case Phase::Wait:
                return "wait";
        }
        return "unknown";
    }
}  // namespace ompl_pushr
