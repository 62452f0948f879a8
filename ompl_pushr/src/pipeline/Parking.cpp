#include "ompl_pushr/pipeline/Parking.h"

#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr
{
    namespace
    {
        // Straight distances tried back along the heading, then ahead, metres.
        constexpr double kParkingDistances[] = {0.3, 0.6, 0.9, 1.2, 1.6};
    }  // namespace

    bool Parking::inTheWay(const SegmentRequest &request, std::size_t k, const std::vector<OrientedBox> &reserved) const
    {
        const MultiRobotProblem &problem = request.problem;
        const OrientedBox here = problem.robots[k].footprint.at(problem.starts[k]);
        if (overlapsAny(here, reserved))
            return true;
        for (std::size_t i = 0; i < problem.robotCount(); ++i)
            if (i != k && request.moving[i] && overlaps(here, problem.robots[i].footprint.at(problem.goals[i])))
                return true;
        return false;
    }

    bool Parking::freeSpot(const SegmentRequest &request, std::size_t k, const Pose2 &pose,
                           const std::vector<OrientedBox> &reserved) const
    {
        const MultiRobotProblem &problem = request.problem;
        if (footprintCollides(model_.footprint, pose, problem.environment))
            return false;
        const OrientedBox there = model_.footprint.at(pose);
        if (overlapsAny(there, reserved))
            return false;
        for (std::size_t i = 0; i < problem.robotCount(); ++i)
        {
            if (i == k)
                continue;
            // Movers end on their goals, the others (parked ones included) stay on theirs.
            const Pose2 &end = request.moving[i] ? problem.goals[i] : problem.starts[i];
            if (overlaps(there, problem.robots[i].footprint.at(end)))
                return false;
        }
        return true;
    }

    unsigned Parking::assign(SegmentRequest &request, const std::vector<bool> &idle,
                             const std::vector<std::vector<OrientedBox>> &reserved, bool everyone) const
    {
        unsigned sent = 0;
        request.parking.resize(request.problem.robotCount(), false);
        for (std::size_t k = 0; k < request.problem.robotCount(); ++k)
        {
            if (!idle[k] || request.moving[k] || !(everyone || inTheWay(request, k, reserved[k])))
                continue;
            const Pose2 here = request.problem.starts[k];
            std::vector<Pose2> candidates;
            for (double distance : kParkingDistances)
                candidates.push_back(offsetAlongHeading(here, -distance));
            for (double distance : kParkingDistances)
                candidates.push_back(offsetAlongHeading(here, distance));
            if (k < homes_.size())
                candidates.push_back(homes_[k]);
            for (const Pose2 &candidate : candidates)
                if (freeSpot(request, k, candidate, reserved[k]))
                {
                    request.problem.robots[k] = model_;
                    request.setGoal(k, candidate);
                    request.parking[k] = true;
                    ++sent;
                    break;
                }
        }
        return sent;
    }
}  // namespace ompl_pushr
