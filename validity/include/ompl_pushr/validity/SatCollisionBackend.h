#ifndef OMPL_PUSHR_VALIDITY_SAT_COLLISION_BACKEND_H
#define OMPL_PUSHR_VALIDITY_SAT_COLLISION_BACKEND_H

#include <cstdint>
#include <vector>

#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/CollisionBackend.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(SatCollisionBackend);

    /** \brief The exact 2-D backend: separating-axis tests (Collision2D.h) against obstacles whose axes and
        circumradii are precomputed once.

        Obstacles are binned once into a uniform grid: each cell lists the obstacles that a footprint
        centred in the cell could reach if its circumradius is at most the grid reach. A query then costs
        one sin/cos for the footprint, the bounds test, and a circumcircle test plus (rarely) a
        separating-axis test per listed obstacle, whatever the number of obstacles. Footprints wider
        than the reach are checked against every obstacle, so any footprint gets an exact answer. */
    class SatCollisionBackend : public CollisionBackend
    {
    public:
        /** \brief Default grid reach, metres: covers the MuSHR footprints (circumradius 0.31 m free, 0.35 m
            carrying) with room for inflation. */
        static constexpr double kDefaultGridReach = 0.5;

        /** \brief Precomputes the obstacle frames and the grid of \e environment for footprints of
            circumradius up to \e gridReach metres. */
        explicit SatCollisionBackend(Environment environment, double gridReach = kDefaultGridReach);

        bool collides(const Footprint &footprint, const Pose2 &pose) const override;

        double clearance(const Footprint &footprint, const Pose2 &pose) const override;

        CollisionBackendType getType() const override { return CollisionBackendType::Sat2D; }

        /** \brief Collision check of an already placed footprint (see makeBoxFrame()); \e pose is still
            needed for the reference-point bounds policy. */
        bool collides(const BoxFrame &car, const Pose2 &pose) const;

        /** \brief Largest footprint circumradius served by the grid, metres. */
        double getGridReach() const { return gridReach_; }

    private:
        /** Obstacle \e index (boxes first, then circles) against the car. */
        bool touchesObstacle(const BoxFrame &car, std::uint32_t index) const
        {
            if (index < boxes_.size())
            {
                const BoxFrame &box = boxes_[index];
                return !boundingCirclesDisjoint(car, box) && overlaps(car, box);
            }
            return overlaps(car, environment_.circleObstacles[index - boxes_.size()]);
        }

        void buildGrid();

        std::vector<BoxFrame> boxes_;
        double gridReach_;
        double gridMinX_{0.0};
        double gridMinY_{0.0};
        double inverseCellSize_{1.0};
        std::uint32_t columns_{0};
        std::uint32_t rows_{0};
        /** Cell c lists cellObstacles_[cellStart_[c] .. cellStart_[c + 1]) (row-major cells). */
        std::vector<std::uint32_t> cellStart_;
        std::vector<std::uint32_t> cellObstacles_;
    };
}  // namespace ompl_pushr

#endif
