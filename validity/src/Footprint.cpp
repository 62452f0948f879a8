#include "ompl_pushr/validity/Footprint.h"

#include <algorithm>
#include <cmath>

namespace ompl_pushr
{
    double Footprint::boundingRadiusAboutAxle() const
    {
        return std::hypot(std::max(front, back), halfWidth);
    }
}  // namespace ompl_pushr
