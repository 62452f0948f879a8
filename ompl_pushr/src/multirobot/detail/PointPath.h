#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_POINT_PATH_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_POINT_PATH_H

#include <algorithm>
#include <cmath>

/* Exact distances between the path of one point under one constant-curvature car motion and a
   segment or an axis-aligned box.

   Relative to a body that stands still, a point of a car driving one arc turns about the turning
   centre (and a point of the world, seen from the car, turns about it the other way); on a
   straight it moves along a segment. So the question "does a car's footprint touch a fixed box or
   disc during the step" reduces to the distances of a few circular arcs (the corners, or the
   disc's centre seen from the car) from a few segments (the other shape's edges), which are
   computed here in closed form: no sampling and no tolerance. */

namespace ompl_pushr::detail
{
    /** \brief A point's path: the circular arc from (startX, startY) turning \e sweep radians (signed,
        counter-clockwise positive) about (centerX, centerY), or the segment to (endX, endY) when
        \e sweep is 0. */
    struct PointPath
    {
        double startX{0.0}, startY{0.0};
        double endX{0.0}, endY{0.0};
        double centerX{0.0}, centerY{0.0};
        double radius{0.0};
        double sweep{0.0};

        bool straight() const { return sweep == 0.0; }

        /** \brief The arc about (cx, cy) from (x, y) through \e angle radians. */
        static PointPath arc(double x, double y, double cx, double cy, double angle)
        {
            const double c = std::cos(angle), s = std::sin(angle);
            const double rx = x - cx, ry = y - cy;
            return {x, y, cx + c * rx - s * ry, cy + s * rx + c * ry, cx, cy, std::hypot(rx, ry), angle};
        }

        /** \brief The segment from (x, y) to (x + dx, y + dy). */
        static PointPath segment(double x, double y, double dx, double dy)
        {
            return {x, y, x + dx, y + dy, 0.0, 0.0, 0.0, 0.0};
        }

        /** \brief Whether the direction from the centre to (x, y) lies within the arc's angular range
            (boundaries included). */
        bool spans(double x, double y) const
        {
            if (std::abs(sweep) >= 2.0 * M_PI)
                return true;
            const double sign = sweep > 0.0 ? 1.0 : -1.0;
            const double ux = startX - centerX, uy = startY - centerY;
            const double vx = endX - centerX, vy = endY - centerY;
            const double qx = x - centerX, qy = y - centerY;
            const double fromStart = sign * (ux * qy - uy * qx);
            const double toEnd = sign * (qx * vy - qy * vx);
            // Up to a half turn the two half-planes meet in the one cone of the arc.
            if (std::abs(sweep) <= M_PI)
                return fromStart >= 0.0 && toEnd >= 0.0;
            // The complement is a cone of less than pi: outside it strictly.
            return !(sign * (vx * qy - vy * qx) > 0.0 && sign * (qx * uy - qy * ux) > 0.0);
        }
    };

    /** \brief Distance from a point to the segment a-b. */
    inline double pointSegmentDistance(double px, double py, double ax, double ay, double bx, double by)
    {
        const double dx = bx - ax, dy = by - ay;
        const double lengthSquared = dx * dx + dy * dy;
        double u = lengthSquared > 0.0 ? ((px - ax) * dx + (py - ay) * dy) / lengthSquared : 0.0;
        u = std::clamp(u, 0.0, 1.0);
        return std::hypot(px - (ax + u * dx), py - (ay + u * dy));
    }

    /** \brief Distance between the segments p-q and a-b (0 when they cross or touch). */
    inline double segmentSegmentDistance(double px, double py, double qx, double qy, double ax, double ay, double bx,
                                         double by)
    {
        const auto side = [](double ox, double oy, double ux, double uy, double x, double y)
        { return (ux - ox) * (y - oy) - (uy - oy) * (x - ox); };
        const double d1 = side(ax, ay, bx, by, px, py), d2 = side(ax, ay, bx, by, qx, qy);
        const double d3 = side(px, py, qx, qy, ax, ay), d4 = side(px, py, qx, qy, bx, by);
        if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
            return 0.0;
        return std::min(
            std::min(pointSegmentDistance(px, py, ax, ay, bx, by), pointSegmentDistance(qx, qy, ax, ay, bx, by)),
            std::min(pointSegmentDistance(ax, ay, px, py, qx, qy), pointSegmentDistance(bx, by, px, py, qx, qy)));
    }

    /** \brief Least distance between a point's path and the segment a-b. On an arc the distance is
        least at an end of either curve, where they cross, or where the arc's radius is normal to the
        segment: all candidates are examined. */
    inline double pathSegmentDistance(const PointPath &path, double ax, double ay, double bx, double by)
    {
        if (path.straight())
            return segmentSegmentDistance(path.startX, path.startY, path.endX, path.endY, ax, ay, bx, by);
        double best = std::min(pointSegmentDistance(path.startX, path.startY, ax, ay, bx, by),
                               pointSegmentDistance(path.endX, path.endY, ax, ay, bx, by));
        const double cx = path.centerX, cy = path.centerY, radius = path.radius;
        const double ends[2][2] = {{ax, ay}, {bx, by}};
        for (const auto &end : ends)
            if (path.spans(end[0], end[1]))
                best = std::min(best, std::abs(std::hypot(end[0] - cx, end[1] - cy) - radius));
        const double dx = bx - ax, dy = by - ay;
        const double length = std::hypot(dx, dy);
        if (length == 0.0)
            return best;
        // Where the circle crosses the segment's line: a + u d with |a + u d - c| = radius.
        const double fx = ax - cx, fy = ay - cy;
        const double half = (fx * dx + fy * dy) / (length * length);
        const double constant = (fx * fx + fy * fy - radius * radius) / (length * length);
        const double discriminant = half * half - constant;
        if (discriminant >= 0.0)
        {
            const double root = std::sqrt(discriminant);
            for (const double u : {-half - root, -half + root})
                if (u >= 0.0 && u <= 1.0 && path.spans(ax + u * dx, ay + u * dy))
                    return 0.0;
        }
        // The arc points whose radius is normal to the segment.
        const double nx = -dy / length * radius, ny = dx / length * radius;
        for (const double sign : {1.0, -1.0})
        {
            const double x = cx + sign * nx, y = cy + sign * ny;
            if (path.spans(x, y))
                best = std::min(best, pointSegmentDistance(x, y, ax, ay, bx, by));
        }
        return best;
    }

    /** \brief Squared distance from a point to the box [-halfX, halfX] x [-halfY, halfY]; 0 inside. */
    inline double squaredDistanceToAxisBox(double x, double y, double halfX, double halfY)
    {
        const double outX = std::max(std::abs(x) - halfX, 0.0);
        const double outY = std::max(std::abs(y) - halfY, 0.0);
        return outX * outX + outY * outY;
    }

    /** \brief Whether some point of the path comes within \e radius (inclusive) of the solid box
        [-halfX, halfX] x [-halfY, halfY]: its start is that close, or else the path nears an edge. */
    inline bool pathNearAxisBox(const PointPath &path, double halfX, double halfY, double radius)
    {
        if (squaredDistanceToAxisBox(path.startX, path.startY, halfX, halfY) <= radius * radius)
            return true;
        const double corners[5][2] = {
            {-halfX, -halfY}, {halfX, -halfY}, {halfX, halfY}, {-halfX, halfY}, {-halfX, -halfY}};
        for (int edge = 0; edge < 4; ++edge)
            if (pathSegmentDistance(path, corners[edge][0], corners[edge][1], corners[edge + 1][0],
                                    corners[edge + 1][1]) <= radius)
                return true;
        return false;
    }

    /** \brief The path's extent along x (axis 0) or y (axis 1): its ends, and on an arc the points
        where the radius is parallel to that axis. */
    inline void pathExtent(const PointPath &path, int axis, double &low, double &high)
    {
        const double start = axis == 0 ? path.startX : path.startY;
        const double end = axis == 0 ? path.endX : path.endY;
        low = std::min(start, end);
        high = std::max(start, end);
        if (path.straight())
            return;
        const double centre = axis == 0 ? path.centerX : path.centerY;
        for (const double sign : {1.0, -1.0})
        {
            const double x = path.centerX + (axis == 0 ? sign * path.radius : 0.0);
            const double y = path.centerY + (axis == 1 ? sign * path.radius : 0.0);
            if (path.spans(x, y))
            {
                low = std::min(low, centre + sign * path.radius);
                high = std::max(high, centre + sign * path.radius);
            }
        }
    }
}  // namespace ompl_pushr::detail

#endif
