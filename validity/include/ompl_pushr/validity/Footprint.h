#ifndef OMPL_PUSHR_VALIDITY_FOOTPRINT_H
#define OMPL_PUSHR_VALIDITY_FOOTPRINT_H

#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/Shapes.h"

namespace ompl_pushr
{
    /** \brief A car's rectangular footprint about its rear axle: it reaches \e front metres ahead of the
        axle, \e back metres behind it, and \e halfWidth to either side. */
    struct Footprint
    {
        double front{0.40};
        double back{0.10};
        double halfWidth{0.175};

        /** \brief The MuSHR planning footprint (0.40 m front, 0.10 m back, 0.35 m wide; docs/original-pushr.md §3.1). */
        static Footprint mushrCar() { return {0.40, 0.10, 0.175}; }

        /** \brief The MuSHR footprint while a block of side \e blockSize sits on its bumper: the block
            extends the front (0.50 m for the 0.1 m cube). */
        static Footprint mushrCarrying(double blockSize = 0.1) { return {0.40 + blockSize, 0.10, 0.175}; }

        /** \brief Total length front + back. */
        double length() const { return front + back; }

        /** \brief The footprint grown by \e margin on every side. */
        Footprint inflated(double margin) const { return {front + margin, back + margin, halfWidth + margin}; }

        /** \brief Radius of the smallest disc about the rear axle that contains the footprint. */
        double boundingRadiusAboutAxle() const;

        /** \brief The footprint placed at a rear-axle pose. */
        OrientedBox at(const Pose2 &pose) const;
    };
}  // namespace ompl_pushr

#endif
