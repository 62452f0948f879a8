#ifndef OMPL_PUSHR_VALIDITY_SHAPES_H
#define OMPL_PUSHR_VALIDITY_SHAPES_H

#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr
{
    /** \brief A rectangle in the plane: centre, orientation and half side lengths along its own x and y
        axes. Geometry is data; the queries are free functions in Collision2D.h. */
    struct OrientedBox
    {
        double centerX{0.0};
        double centerY{0.0};
        double yaw{0.0};
        double halfLength{0.0};  ///< half extent along the box's own x axis
        double halfWidth{0.0};   ///< half extent along the box's own y axis

        /** \brief A square of side \e side centred at \e centre and turned by its yaw (a block). */
        static OrientedBox square(const Pose2 &centre, double side)
        {
            return {centre.x, centre.y, centre.yaw, 0.5 * side, 0.5 * side};
        }
    };

    /** \brief A disc in the plane. */
    struct Circle
    {
        double centerX{0.0};
        double centerY{0.0};
        double radius{0.0};
    };
}  // namespace ompl_pushr

#endif
