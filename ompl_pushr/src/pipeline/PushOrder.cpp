#include "ompl_pushr/pipeline/PushOrder.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr
{
    namespace
    {
        // Boxes per metre of straight stretch in a corridor (the car is 0.5 m long: they overlap).
        constexpr double kCorridorSpacing = 0.25;

        std::vector<OrientedBox> corridor(const Footprint &footprint, const Pose2 &end, double length)
        {
            std::vector<OrientedBox> boxes;
            const int count = static_cast<int>(std::ceil(length / kCorridorSpacing - 1e-9));
            for (int k = 0; k <= count; ++k)
                boxes.push_back(footprint.at(offsetAlongHeading(end, -std::min(length, k * kCorridorSpacing))));
            return boxes;
        }

        PushPlaces placesOf(const Block &block, const CarGeometry &car, double straightLength)
        {
            const Footprint footprint = Footprint::planning(car);
            const Pose2 standoff = car.standoffPose(block.start, block.size);
            const Pose2 contact = car.contactPose(block.goal, block.size);
            return {OrientedBox::square(block.start, block.size),
                    OrientedBox::square(block.goal, block.size),
                    footprint.at(standoff),
                    footprint.at(contact),
                    corridor(footprint, standoff, straightLength),
                    corridor(Footprint::carrying(block.size, car), contact, straightLength)};
        }

        /** Why block j must be delivered before block i, or "". */
        std::string precedenceReason(const PushPlaces &j, const PushPlaces &i, const std::string &nameI,
                                     const std::string &nameJ)
        {
            if (overlaps(i.blockAtGoal, j.blockAtStart))
                return nameI + "'s goal covers " + nameJ + "'s start";
            if (overlaps(i.blockAtGoal, j.carAtStandoff))
                return nameI + " on its goal blocks the car that gets behind " + nameJ;
            if (overlaps(i.blockAtGoal, j.carAtGoal))
                return nameI + " on its goal blocks the car that delivers " + nameJ;
            if (overlaps(j.blockAtStart, i.carAtStandoff))
                return nameJ + " at its start blocks the car that gets behind " + nameI;
            if (overlaps(j.blockAtStart, i.carAtGoal))
                return nameJ + " at its start blocks the car that delivers " + nameI;
            return "";
        }
    }  // namespace

    PushOrder::PushOrder(const Scenario &scenario, double straightLength)
    {
        const std::size_t m = scenario.blockCount();
        for (const Block &block : scenario.blocks)
        {
            names_.push_back(block.name);
            places_.push_back(placesOf(block, scenario.physics.car, std::max(straightLength, 0.0)));
        }
        before_.assign(m, std::vector<std::string>(m));
        for (std::size_t j = 0; j < m; ++j)
            for (std::size_t i = 0; i < m; ++i)
                if (i != j)
                    before_[j][i] = precedenceReason(places_[j], places_[i], names_[i], names_[j]);
    }

    std::string PushOrder::sameRoundConflict(int i, int j) const
    {
        if (!before_[i][j].empty())
            return before_[i][j];
        if (!before_[j][i].empty())
            return before_[j][i];
        if (overlaps(places_[i].carAtStandoff, places_[j].carAtStandoff))
            return "the cars behind " + names_[i] + " and " + names_[j] + " would overlap";
        if (overlaps(places_[i].carAtGoal, places_[j].carAtGoal))
            return "the cars delivering " + names_[i] + " and " + names_[j] + " would overlap";
        for (const auto &[a, b] : {std::pair{i, j}, std::pair{j, i}})
        {
            if (overlapsAny(places_[a].carAtGoal, places_[b].pushCorridor))
                return "the car delivering " + names_[a] + " stands where " + names_[b] + " is pushed straight in";
            if (overlapsAny(places_[a].carAtStandoff, places_[b].approachCorridor))
                return "the car behind " + names_[a] + " stands where the car behind " + names_[b] + " drives in";
        }
        return "";
    }

    std::optional<std::string> PushOrder::findCycle() const
    {
        const int m = static_cast<int>(places_.size());
        // Depth-first search for a back edge of "before"; the path on the stack is the cycle.
        std::vector<int> state(m, 0), stack;
        std::function<std::optional<std::string>(int)> visit = [&](int j) -> std::optional<std::string>
        {
            state[j] = 1;
            stack.push_back(j);
            for (int i = 0; i < m; ++i)
            {
                if (before_[j][i].empty())
                    continue;
                if (state[i] == 1)
                {
                    std::string why;
                    std::size_t k = 0;
                    while (stack[k] != i)
                        ++k;
                    for (; k < stack.size(); ++k)
                    {
                        const int from = stack[k];
                        const int to = k + 1 < stack.size() ? stack[k + 1] : i;
                        why += (why.empty() ? "" : "; ") + names_[from] + " must be delivered before " + names_[to] +
                               " (" + before_[from][to] + ")";
                    }
                    return why;
                }
                if (state[i] == 0)
                    if (auto cycle = visit(i))
                        return cycle;
            }
            stack.pop_back();
            state[j] = 2;
            return std::nullopt;
        };
        for (int j = 0; j < m; ++j)
            if (state[j] == 0)
                if (auto cycle = visit(j))
                    return cycle;
        return std::nullopt;
    }

    std::vector<std::vector<int>> PushOrder::splitRounds(const std::vector<std::vector<int>> &rounds) const
    {
        std::vector<std::vector<int>> split;
        for (const std::vector<int> &round : rounds)
        {
            std::vector<int> pending = round;  // robot -> block still to place in a sub-round
            bool progress = true;
            while (progress)
            {
                progress = false;
                std::vector<int> sub(round.size(), -1);
                for (std::size_t robot = 0; robot < round.size(); ++robot)
                {
                    const int b = pending[robot];
                    if (b < 0)
                        continue;
                    bool free = true;
                    for (std::size_t other = 0; other < round.size() && free; ++other)
                    {
                        // Waits for pending predecessors; shares the sub-round only without conflicts.
                        if (other != robot && pending[other] >= 0 && !before_[pending[other]][b].empty())
                            free = false;
                        if (sub[other] >= 0 && !sameRoundConflict(sub[other], b).empty())
                            free = false;
                    }
                    if (free)
                    {
                        sub[robot] = b;
                        progress = true;
                    }
                }
                if (!progress)
                    break;
                for (std::size_t robot = 0; robot < round.size(); ++robot)
                    if (sub[robot] >= 0)
                        pending[robot] = -1;
                split.push_back(std::move(sub));
            }
            // A precedence cycle inside the round: what is left goes together (the planner says why it fails).
            if (std::any_of(pending.begin(), pending.end(), [](int b) { return b >= 0; }))
                split.push_back(pending);
        }
        return split;
    }
}  // namespace ompl_pushr
