#ifndef OMPL_PUSHR_PIPELINE_PUSH_ORDER_H
#define OMPL_PUSHR_PIPELINE_PUSH_ORDER_H

#include <optional>
#include <string>
#include <vector>

#include "ompl_pushr/scenario/Scenario.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    /** \brief The places a push of one block occupies for good or for a while: the block at its start and
        at its goal, and the car (planning footprint) behind the block where the approach ends and where the
        push ends. Fixed by the scenario: a block is pushed along its own yaw. */
    struct PushPlaces
    {
        OrientedBox blockAtStart;
        OrientedBox blockAtGoal;
        OrientedBox carAtStandoff;
        OrientedBox carAtGoal;
        /** \brief The car on the straight final approach (the longest one planned), before the standoff. */
        std::vector<OrientedBox> approachCorridor;
        /** \brief The car with the block on the straight final push (the longest one planned), up to the
            goal. */
        std::vector<OrientedBox> pushCorridor;
    };

    /** \brief Which blocks must be delivered before which, and which cannot be pushed in the same round,
        from where the pushes need to be (PushPlaces).

        Block j must be delivered before block i when block i, once on its goal (for good), would stand on
        j's start, on the car approaching j, or on the car delivering j; or when block j, still at its start,
        would stand where the car approaching or delivering i does. Two pushes cannot share a round when their cars
       would stand on one another at the standoff or at the goal (CL-CBS keeps arrived robots on their goals), or when
       one must precede the other. A cycle of "before" has no order at all: the scenario is infeasible for pushing cars.
     */
    class PushOrder
    {
    public:
        /** \brief \e straightLength: the longest straight final stretch planned (finalStraightLength). */
        PushOrder(const Scenario &scenario, double straightLength);

        /** \brief The places of block \e b's push. */
        const PushPlaces &places(int b) const { return places_[b]; }

        /** \brief Whether block \e j must be delivered before block \e i, and why (empty if not). */
        const std::string &precedence(int j, int i) const { return before_[j][i]; }

        /** \brief Why blocks \e i and \e j cannot be pushed in the same round (empty if they can). */
        std::string sameRoundConflict(int i, int j) const;

        /** \brief A cycle of precedences, explained ("block1 must come before block2: ...; block2 must come
            before block1: ..."), or nothing when an order exists. */
        std::optional<std::string> findCycle() const;

        /** \brief The rounds (rounds[r][robot] = block or -1) with every round whose pushes conflict split
            into consecutive rounds that do not, respecting the precedences inside it (robots keep their
            blocks). A round with a precedence cycle is left as it is. */
        std::vector<std::vector<int>> splitRounds(const std::vector<std::vector<int>> &rounds) const;

    private:
        std::vector<std::string> names_;
        std::vector<PushPlaces> places_;
        std::vector<std::vector<std::string>> before_;
    };
}  // namespace ompl_pushr

#endif
