#include "ompl_pushr/validity/CollisionBackend.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "ompl_pushr/validity/FclCollisionBackend.h"
#include "ompl_pushr/validity/SatCollisionBackend.h"

namespace ompl_pushr
{
    namespace
    {
        void require(bool condition, const std::string &what)
        {
            if (!condition)
                throw std::invalid_argument("collision environment: " + what);
        }

        bool finite(double value)
        {
            return std::isfinite(value);
        }
    }  // namespace

    CollisionBackend::CollisionBackend(Environment environment) : environment_(std::move(environment))
    {
        const WorkspaceBounds &bounds = environment_.bounds;
        require(finite(bounds.minX) && finite(bounds.minY) && finite(bounds.maxX) && finite(bounds.maxY),
                "the bounds must be finite");
        require(bounds.minX <= bounds.maxX && bounds.minY <= bounds.maxY, "the bounds are inverted");
        require(finite(environment_.boundsMargin), "the bounds margin must be finite");
        for (std::size_t i = 0; i < environment_.boxObstacles.size(); ++i)
        {
            const OrientedBox &box = environment_.boxObstacles[i];
            require(finite(box.centerX) && finite(box.centerY) && finite(box.yaw) && finite(box.halfLength) &&
                        finite(box.halfWidth) && box.halfLength >= 0.0 && box.halfWidth >= 0.0,
                    "box obstacle " + std::to_string(i) + " has non-finite or negative geometry");
        }
        for (std::size_t i = 0; i < environment_.circleObstacles.size(); ++i)
        {
            const Circle &circle = environment_.circleObstacles[i];
            require(finite(circle.centerX) && finite(circle.centerY) && finite(circle.radius) && circle.radius >= 0.0,
                    "circle obstacle " + std::to_string(i) + " has non-finite or negative geometry");
        }
    }

    std::string toString(CollisionBackendType type)
    {
        return type == CollisionBackendType::Sat2D ? "sat2d" : "fcl";
    }

    CollisionBackendType parseCollisionBackendType(const std::string &name)
    {
        std::string lower(name);
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (lower == "sat2d" || lower == "sat")
            return CollisionBackendType::Sat2D;
        if (lower == "fcl")
            return CollisionBackendType::Fcl;
        throw std::invalid_argument("unknown collision backend '" + name + "' (expected sat2d or fcl)");
    }

    CollisionBackendPtr makeCollisionBackend(CollisionBackendType type, const Environment &environment,
                                             double footprintRadiusHint)
    {
        if (type == CollisionBackendType::Fcl)
            return std::make_shared<FclCollisionBackend>(environment);
        return std::make_shared<SatCollisionBackend>(environment, footprintRadiusHint);
    }
}  // namespace ompl_pushr
