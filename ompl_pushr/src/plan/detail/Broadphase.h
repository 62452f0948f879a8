#ifndef OMPL_PUSHR_PLAN_DETAIL_BROADPHASE_H
#define OMPL_PUSHR_PLAN_DETAIL_BROADPHASE_H

#include <functional>
#include <memory>
#include <vector>

#include "detail/MotionModel.h"

namespace ompl_pushr::plan_check
{
    /** Prunes pairs in space and time: for one time window, every mover's bounding box of what it sweeps in
        the window (the union of its steps' exact swept boxes, grown by a margin) goes into an FCL dynamic
        AABB tree, and the pairs whose boxes meet, among movers and against the static obstacles' tree
        (built once), are the only ones the narrow phase examines in that window. */
    class WindowBroadphase
    {
    public:
        using PairVisitor = std::function<void(std::size_t, std::size_t)>;

        /** \e margin grows every mover's box (the clearance horizon: pairs closer than it are measured). */
        WindowBroadphase(const Scene &scene, double margin);
        ~WindowBroadphase();

        /** Calls onMovers(a, b) with a < b for the movers whose boxes over [from, to] meet, and
            onObstacle(mover, obstacle) for the mover-obstacle pairs whose boxes meet. Windows must be visited
            in increasing time. */
        void visit(double from, double to, const PairVisitor &onMovers, const PairVisitor &onObstacle);

    private:
        struct Objects;

        /** The union of the swept boxes of \e mover's steps that overlap [from, to]. */
        Aabb windowBox(std::size_t mover, double from, double to);

        const Scene &scene_;
        double margin_;
        std::vector<std::size_t> cursors_;
        std::unique_ptr<Objects> objects_;
    };
}  // namespace ompl_pushr::plan_check

#endif
