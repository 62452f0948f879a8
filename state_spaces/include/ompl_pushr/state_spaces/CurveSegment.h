#ifndef OMPL_PUSHR_STATE_SPACES_CURVE_SEGMENT_H
#define OMPL_PUSHR_STATE_SPACES_CURVE_SEGMENT_H

#include <cmath>
#include <vector>

namespace ompl_pushr
{
    /** \brief One piece of a steering curve: an arc of the curve's turning radius or a straight; \e length in
        metres, negative = reverse gear. */
    struct CurveSegment
    {
        enum class Kind
        {
            Left,
            Straight,
            Right
        };
        Kind kind;
        double length;
    };

    /** \brief Total arc length of a curve (sum of |length|), metres. */
    inline double curveLength(const std::vector<CurveSegment> &segments)
    {
        double length = 0.0;
        for (const CurveSegment &segment : segments)
            length += std::fabs(segment.length);
        return length;
    }

    /** \brief Signed curvature of a piece on a curve of turning radius \e radius (1/m, positive = left). */
    inline double curvatureOf(CurveSegment::Kind kind, double radius)
    {
        switch (kind)
        {
            case CurveSegment::Kind::Left:
                return 1.0 / radius;
            case CurveSegment::Kind::Right:
                return -1.0 / radius;
            default:
                return 0.0;
        }
    }
}  // namespace ompl_pushr

#endif
