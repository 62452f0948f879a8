#ifndef OMPL_PUSHR_VALIDITY_FOOTPRINT_H
#define OMPL_PUSHR_VALIDITY_FOOTPRINT_H

#include <cmath>

#include "ompl_pushr/state_spaces/CarGeometry.h"
#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/Shapes.h"

namespace ompl_pushr
{
    /** \brief A car's rectangular footprint about its rear axle: it reaches \e front metres ahead of the
        axle, \e back metres behind it, and \e halfWidth to either side. Footprints are derived from the one
        CarGeometry: body() for physical contact (simulator, plan checker), planning() for planners and
        the MPC (body plus padding), carrying() while a block rides on the bumper. */
    struct Footprint
    {
        double front{0.40};
        double back{0.10};
        double halfWidth{0.175};

        /** \brief The physical body: bumper face ahead, the back behind, the body's width. */
        static Footprint body(const CarGeometry &car = {})
        {
            return {car.bumperAhead, car.rearOverhang, car.halfWidth};
        }

        /** \brief The body grown by the planning padding (MuSHR: 0.40 m ahead, 0.10 m behind, 0.35 m wide). */
        static Footprint planning(const CarGeometry &car = {})
        {
            return {car.bumperAhead + car.frontPadding, car.rearOverhang + car.rearPadding,
                    car.halfWidth + car.sidePadding};
        }

        /** \brief The planning footprint while a block of side \e blockSize is pushed: it covers the block from
            the push's start, when its face is CarGeometry::pushStandoff() ahead of the bumper, to the end, when
            it rides on the bumper, plus the front padding (MuSHR with the 0.1 m cube: 0.53 m ahead). */
        static Footprint carrying(double blockSize, const CarGeometry &car = {})
        {
            const Footprint body = carryingBody(blockSize, car);
            return {body.front + car.frontPadding, body.back + car.rearPadding, body.halfWidth + car.sidePadding};
        }

        /** \brief carrying() without the padding: the body and the block from the push's start to its end. */
        static Footprint carryingBody(double blockSize, const CarGeometry &car = {})
        {
            const double blockHalfWidth = 0.5 * blockSize;
            return {car.bumperAhead + car.pushStandoff() + blockSize, car.rearOverhang,
                    car.halfWidth > blockHalfWidth ? car.halfWidth : blockHalfWidth};
        }

        /** \brief The MuSHR planning footprint (planning() of the default CarGeometry). */
        static Footprint mushrCar() { return planning(); }

        /** \brief The MuSHR carrying footprint for a block of side \e blockSize (carrying() of the default
            CarGeometry). */
        static Footprint mushrCarrying(double blockSize = 0.1) { return carrying(blockSize); }

        /** \brief Total length front + back. */
        double length() const { return front + back; }

        /** \brief The footprint grown by \e margin on every side. */
        Footprint inflated(double margin) const { return {front + margin, back + margin, halfWidth + margin}; }

        /** \brief Radius of the smallest disc about the rear axle that contains the footprint. */
        double boundingRadiusAboutAxle() const;

        /** \brief How far the rectangle's centre lies ahead of the rear axle. */
        double centreAhead() const { return 0.5 * (front - back); }

        /** \brief The footprint placed at a rear-axle pose: the one placement of a car's box. */
        OrientedBox at(const Pose2 &pose) const
        {
            const double ahead = centreAhead();
            return {pose.x + ahead * std::cos(pose.yaw), pose.y + ahead * std::sin(pose.yaw), pose.yaw, 0.5 * length(),
                    halfWidth};
        }
    };
}  // namespace ompl_pushr

#endif
