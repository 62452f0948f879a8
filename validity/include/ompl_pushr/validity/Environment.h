#ifndef OMPL_PUSHR_VALIDITY_ENVIRONMENT_H
#define OMPL_PUSHR_VALIDITY_ENVIRONMENT_H

#include <vector>

#include "ompl_pushr/validity/Shapes.h"

namespace ompl_pushr
{
    /** \brief Axis-aligned workspace rectangle, metres. */
    struct WorkspaceBounds
    {
        double minX{0.0};
        double minY{0.0};
        double maxX{4.0};
        double maxY{6.0};

        double width() const { return maxX - minX; }
        double height() const { return maxY - minY; }
        bool contains(double x, double y) const { return x >= minX && x <= maxX && y >= minY && y <= maxY; }
    };

    /** \brief What must stay inside the workspace. */
    enum class BoundsPolicy
    {
        /** The whole footprint inside the bounds grown by Environment::boundsMargin (default). */
        FootprintInside,
        /** Only the rear-axle reference point inside the bounds: the original PuSHR behaviour, which
            needs a physical arena larger than the 4 x 6 m workspace (docs/original-pushr.md §2.2). */
        ReferencePointOnly
    };

    /** \brief The static world a car moves in: workspace bounds with a policy, and obstacles. Blocks
        that are not being carried are box obstacles. */
    struct Environment
    {
        WorkspaceBounds bounds;
        BoundsPolicy boundsPolicy{BoundsPolicy::FootprintInside};
        /** \brief How far the footprint may reach beyond the bounds (FootprintInside policy), metres. */
        double boundsMargin{0.5};
        std::vector<OrientedBox> boxObstacles;
        std::vector<Circle> circleObstacles;

        std::size_t obstacleCount() const { return boxObstacles.size() + circleObstacles.size(); }
    };
}  // namespace ompl_pushr

#endif
