#include "ompl_pushr/sim/BlockContact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_pushr
{
    namespace
    {
        /** The block face becomes the reference only when it is clearly the face of least penetration;
            otherwise the car's face is, so the manifold does not flip between faces from step to step. */
        constexpr double kReferenceBias = 5e-4;

        /** Contact points closer than this along the face are one point. */
        constexpr double kSamePoint = 1e-9;

        struct Vec2
        {
            double x, y;
        };

        double dot(const Vec2 &a, const Vec2 &b)
        {
            return a.x * b.x + a.y * b.y;
        }
        double cross(const Vec2 &a, const Vec2 &b)
        {
            return a.x * b.y - a.y * b.x;
        }
        Vec2 operator-(const Vec2 &a, const Vec2 &b)
        {
            return {a.x - b.x, a.y - b.y};
        }
        Vec2 operator+(const Vec2 &a, const Vec2 &b)
        {
            return {a.x + b.x, a.y + b.y};
        }
        Vec2 operator*(double s, const Vec2 &a)
        {
            return {s * a.x, s * a.y};
        }

        /** A box as a counter-clockwise polygon: vertex i starts edge i, whose outward normal is normal i
            (front, left, back, right of the box's own frame). */
        struct BoxPolygon
        {
            Vec2 vertex[4];
            Vec2 normal[4];
        };

        BoxPolygon toPolygon(const BoxFrame &box)
        {
            const Vec2 centre{box.centerX, box.centerY};
            const Vec2 along{box.axisX, box.axisY};
            const Vec2 across{-box.axisY, box.axisX};
            const Vec2 l = box.halfLength * along;
            const Vec2 w = box.halfWidth * across;
            BoxPolygon polygon;
            polygon.vertex[0] = centre + l - w;
            polygon.vertex[1] = centre + l + w;
            polygon.vertex[2] = centre - l + w;
            polygon.vertex[3] = centre - l - w;
            polygon.normal[0] = along;
            polygon.normal[1] = across;
            polygon.normal[2] = -1.0 * along;
            polygon.normal[3] = -1.0 * across;
            return polygon;
        }

        /** The largest separation of \e other from the faces of \e polygon, and the face that has it. */
        double maxSeparation(const BoxPolygon &polygon, const BoxPolygon &other, int &face)
        {
            double best = -std::numeric_limits<double>::infinity();
            for (int i = 0; i < 4; ++i)
            {
                double least = std::numeric_limits<double>::infinity();
                for (int k = 0; k < 4; ++k)
                    least = std::min(least, dot(polygon.normal[i], other.vertex[k] - polygon.vertex[i]));
                if (least > best)
                {
                    best = least;
                    face = i;
                }
            }
            return best;
        }

        /** Keeps the part of segment [a, b] where dot(direction, p) >= offset; false if nothing is left. */
        bool clipSegment(Vec2 &a, Vec2 &b, const Vec2 &direction, double offset)
        {
            const double da = dot(direction, a) - offset;
            const double db = dot(direction, b) - offset;
            if (da < 0.0 && db < 0.0)
                return false;
            if (da < 0.0)
                a = a + (da / (da - db)) * (b - a);
            else if (db < 0.0)
                b = b + (db / (db - da)) * (a - b);
            return true;
        }

        /** Solves the 2 x 2 system m x = r; false if singular. */
        bool solve2(const double m[2][2], const double r[2], double x[2])
        {
            const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            const double scale = std::fabs(m[0][0] * m[1][1]) + std::fabs(m[0][1] * m[1][0]);
            if (!(std::fabs(det) > 1e-14 * scale) || scale == 0.0)
                return false;
            x[0] = (r[0] * m[1][1] - m[0][1] * r[1]) / det;
            x[1] = (m[0][0] * r[1] - m[1][0] * r[0]) / det;
            return true;
        }

        /** Solves the 3 x 3 system m x = r by Cramer's rule; false if singular. */
        bool solve3(const double m[3][3], const double r[3], double x[3])
        {
            auto det3 = [](const double a[3][3])
            {
                return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
            };
            const double det = det3(m);
            double scale = 0.0;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    scale = std::max(scale, std::fabs(m[i][j]));
            if (!(std::fabs(det) > 1e-14 * scale * scale * scale) || scale == 0.0)
                return false;
            for (int c = 0; c < 3; ++c)
            {
                double replaced[3][3];
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        replaced[i][j] = j == c ? r[i] : m[i][j];
                x[c] = det3(replaced) / det;
            }
            return true;
        }

        /** One contact point in the block's frame of reference: its offset from the block centre, the rows
            of the contact Jacobian (normal and tangential velocity of the block's material point for a block
            twist (vx, vy, omega)), and the block velocities the pushing car asks for there. */
        struct ContactRow
        {
            Vec2 offset;
            double normalRow[3];
            double tangentRow[3];
            double requiredNormal;  ///< the block's normal velocity that closes the gap exactly
            double pusherTangent;   ///< the car's tangential velocity there
        };

        double dot3(const double a[3], const double b[3])
        {
            return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        }

        /** A candidate block twist (vx, vy, omega at the centre) and how badly it breaks its mode's
            conditions (0 = consistent). */
        struct Candidate
        {
            double twist[3]{0.0, 0.0, 0.0};
            double violation{std::numeric_limits<double>::infinity()};
            PushMode mode{PushMode::Free};
        };

        class ModeSolver
        {
        public:
            ModeSolver(const BlockContactManifold &contact, double blockX, double blockY, const RigidMotion &pusher,
                       double friction, double limitSurfaceRadius, double duration)
                : normal_{contact.normalX, contact.normalY},
                  tangent_{-contact.normalY, contact.normalX},
                  friction_(friction),
                  momentScale_(limitSurfaceRadius * limitSurfaceRadius)
            {
                for (unsigned i = 0; i < contact.count && i < 2; ++i)
                {
                    const Vec2 point{contact.pointX[i], contact.pointY[i]};
                    if (count_ == 1 &&
                        std::fabs(dot(tangent_, point - Vec2{contact.pointX[0], contact.pointY[0]})) < kSamePoint)
                        continue;
                    ContactRow &row = rows_[count_++];
                    row.offset = point - Vec2{blockX, blockY};
                    row.normalRow[0] = normal_.x;
                    row.normalRow[1] = normal_.y;
                    row.normalRow[2] = cross(row.offset, normal_);
                    row.tangentRow[0] = tangent_.x;
                    row.tangentRow[1] = tangent_.y;
                    row.tangentRow[2] = cross(row.offset, tangent_);
                    Vec2 velocity;
                    pusher.velocityAt(point.x, point.y, velocity.x, velocity.y);
                    row.requiredNormal = dot(normal_, velocity) - contact.gap[i] / duration;
                    row.pusherTangent = dot(tangent_, velocity);
                    scale_ = std::max({scale_, std::fabs(row.requiredNormal), std::fabs(row.pusherTangent)});
                }
            }

            QuasistaticPush solve() const
            {
                const double tolerance = 1e-9 * (1.0 + scale_);
                Candidate best;
                auto consider = [&](const Candidate &candidate)
                {
                    if (candidate.violation < best.violation)
                        best = candidate;
                    return candidate.violation <= tolerance;
                };
                bool found = consider(free());
                if (!found && count_ == 2)
                    found = consider(stickOnFace()) || consider(slide(+1.0, 0, 2)) || consider(slide(-1.0, 0, 2));
                for (unsigned i = 0; i < count_ && !found; ++i)
                    found = consider(stickAtPoint(i)) || consider(slide(+1.0, i, 1)) || consider(slide(-1.0, i, 1));
                QuasistaticPush result;
                result.block.vx = best.twist[0];
                result.block.vy = best.twist[1];
                result.block.omega = best.twist[2];
                result.mode = found ? best.mode : PushMode::Unresolved;
                return result;
            }

        private:
            /** The twist of a contact wrench through the ellipsoidal limit surface. */
            void twistOf(const double wrench[3], double twist[3]) const
            {
                twist[0] = wrench[0];
                twist[1] = wrench[1];
                twist[2] = wrench[2] / momentScale_;
            }

            /** How far the points not in \e active would penetrate under \e twist. */
            double separationViolation(const double twist[3], unsigned first, unsigned count) const
            {
                double violation = 0.0;
                for (unsigned i = 0; i < count_; ++i)
                    if (i < first || i >= first + count)
                        violation = std::max(violation, rows_[i].requiredNormal - dot3(rows_[i].normalRow, twist));
                return violation;
            }

            Candidate free() const
            {
                Candidate candidate;
                candidate.mode = PushMode::Free;
                candidate.violation = separationViolation(candidate.twist, 0, 0);
                return candidate;
            }

            /** Both end points stick: the block moves with the car (up to closing the gaps). Consistent when
                the wrench that twist needs lies in the line contact's wrench cone: pushing, inside the
                friction cone, and with its line of action crossing the contact segment. */
            Candidate stickOnFace() const
            {
                Candidate candidate;
                candidate.mode = PushMode::Stick;
                const double m[3][3] = {{rows_[0].normalRow[0], rows_[0].normalRow[1], rows_[0].normalRow[2]},
                                        {rows_[1].normalRow[0], rows_[1].normalRow[1], rows_[1].normalRow[2]},
                                        {rows_[0].tangentRow[0], rows_[0].tangentRow[1], rows_[0].tangentRow[2]}};
                const double r[3] = {rows_[0].requiredNormal, rows_[1].requiredNormal, rows_[0].pusherTangent};
                if (!solve3(m, r, candidate.twist))
                    return candidate;
                const Vec2 force{candidate.twist[0], candidate.twist[1]};
                const double moment = momentScale_ * candidate.twist[2];
                const double normalForce = dot(normal_, force);
                const double tangentForce = dot(tangent_, force);
                // The line of action crosses the face at tangential coordinate (a f_t - m) / f_n, with a the
                // face's normal offset from the centre.
                const double offset = dot(normal_, rows_[0].offset);
                const double s0 = dot(tangent_, rows_[0].offset);
                const double s1 = dot(tangent_, rows_[1].offset);
                const double crossing = offset * tangentForce - moment;  // f_n times the crossing coordinate
                const double length = std::fabs(s1 - s0);
                candidate.violation = std::max({0.0, -normalForce, std::fabs(tangentForce) - friction_ * normalForce,
                                                (std::min(s0, s1) * normalForce - crossing) / length,
                                                (crossing - std::max(s0, s1) * normalForce) / length});
                return candidate;
            }

            /** Point \e i alone sticks; the block pivots about it. */
            Candidate stickAtPoint(unsigned i) const
            {
                Candidate candidate;
                candidate.mode = PushMode::Pivot;
                const ContactRow &row = rows_[i];
                double normalTwist[3], tangentTwist[3];
                twistOf(row.normalRow, normalTwist);
                twistOf(row.tangentRow, tangentTwist);
                const double m[2][2] = {{dot3(row.normalRow, normalTwist), dot3(row.normalRow, tangentTwist)},
                                        {dot3(row.tangentRow, normalTwist), dot3(row.tangentRow, tangentTwist)}};
                const double r[2] = {row.requiredNormal, row.pusherTangent};
                double force[2];
                if (!solve2(m, r, force))
                    return candidate;
                for (int k = 0; k < 3; ++k)
                    candidate.twist[k] = force[0] * normalTwist[k] + force[1] * tangentTwist[k];
                candidate.violation = std::max({0.0, -force[0], std::fabs(force[1]) - friction_ * force[0],
                                                separationViolation(candidate.twist, i, 1)});
                return candidate;
            }

            /** Points [first, first + count) slide with the block moving along +-tangent relative to the car
                (\e direction); friction on the block opposes that, at the edge of the cone. */
            Candidate slide(double direction, unsigned first, unsigned count) const
            {
                Candidate candidate;
                candidate.mode = count == 2 ? PushMode::Slide : PushMode::Pivot;
                const Vec2 forceDirection = normal_ - (direction * friction_) * tangent_;
                double columns[2][3];
                for (unsigned k = 0; k < count; ++k)
                {
                    const ContactRow &row = rows_[first + k];
                    const double wrench[3] = {forceDirection.x, forceDirection.y, cross(row.offset, forceDirection)};
                    twistOf(wrench, columns[k]);
                }
                double normalForce[2] = {0.0, 0.0};
                if (count == 1)
                {
                    const double g = dot3(rows_[first].normalRow, columns[0]);
                    if (!(std::fabs(g) > 1e-14))
                        return candidate;
                    normalForce[0] = rows_[first].requiredNormal / g;
                }
                else
                {
                    const double m[2][2] = {
                        {dot3(rows_[0].normalRow, columns[0]), dot3(rows_[0].normalRow, columns[1])},
                        {dot3(rows_[1].normalRow, columns[0]), dot3(rows_[1].normalRow, columns[1])}};
                    const double r[2] = {rows_[0].requiredNormal, rows_[1].requiredNormal};
                    if (!solve2(m, r, normalForce))
                        return candidate;
                }
                for (unsigned k = 0; k < count; ++k)
                    for (int c = 0; c < 3; ++c)
                        candidate.twist[c] += normalForce[k] * columns[k][c];
                const double slip = dot3(rows_[first].tangentRow, candidate.twist) - rows_[first].pusherTangent;
                candidate.violation = std::max({0.0, -normalForce[0], -normalForce[1], -direction * slip,
                                                separationViolation(candidate.twist, first, count)});
                return candidate;
            }

            Vec2 normal_;
            Vec2 tangent_;
            double friction_;
            double momentScale_;
            ContactRow rows_[2];
            unsigned count_{0};
            double scale_{0.0};
        };
    }  // namespace

    const char *toString(PushMode mode)
    {
        switch (mode)
        {
            case PushMode::Free:
                return "free";
            case PushMode::Stick:
                return "stick";
            case PushMode::Slide:
                return "slide";
            case PushMode::Pivot:
                return "pivot";
            case PushMode::Unresolved:
                return "unresolved";
        }
        return "unknown";
    }

    RigidMotion carMotion(const Pose2 &pose, double speed, double curvature)
    {
        return {pose.x, pose.y, speed * std::cos(pose.yaw), speed * std::sin(pose.yaw), speed * curvature};
    }

    BlockContactManifold findBlockContact(const BoxFrame &car, const BoxFrame &block, double tolerance)
    {
        BlockContactManifold manifold;
        const BoxPolygon carPolygon = toPolygon(car);
        const BoxPolygon blockPolygon = toPolygon(block);
        int carFace = 0, blockFace = 0;
        const double carSeparation = maxSeparation(carPolygon, blockPolygon, carFace);
        if (carSeparation > tolerance)
            return manifold;
        const double blockSeparation = maxSeparation(blockPolygon, carPolygon, blockFace);
        if (blockSeparation > tolerance)
            return manifold;

        const bool carReference = !(blockSeparation > carSeparation + kReferenceBias);
        const BoxPolygon &reference = carReference ? carPolygon : blockPolygon;
        const BoxPolygon &incident = carReference ? blockPolygon : carPolygon;
        const int face = carReference ? carFace : blockFace;
        const Vec2 normal = reference.normal[face];
        const Vec2 faceStart = reference.vertex[face];
        const Vec2 faceEnd = reference.vertex[(face + 1) % 4];

        // The incident face is the one turned most against the reference normal.
        int incidentFace = 0;
        double mostOpposed = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 4; ++k)
        {
            const double alignment = dot(incident.normal[k], normal);
            if (alignment < mostOpposed)
            {
                mostOpposed = alignment;
                incidentFace = k;
            }
        }
        Vec2 a = incident.vertex[incidentFace];
        Vec2 b = incident.vertex[(incidentFace + 1) % 4];
        const Vec2 faceDirection{faceEnd.x - faceStart.x, faceEnd.y - faceStart.y};
        const double faceLength = std::hypot(faceDirection.x, faceDirection.y);
        const Vec2 along{faceDirection.x / faceLength, faceDirection.y / faceLength};
        if (!clipSegment(a, b, along, dot(along, faceStart)) || !clipSegment(a, b, -1.0 * along, -dot(along, faceEnd)))
            return manifold;

        for (const Vec2 &point : {a, b})
        {
            const double separation = dot(normal, point - faceStart);
            if (separation > tolerance)
                continue;
            if (manifold.count == 1 &&
                std::fabs(dot(along, point - Vec2{manifold.pointX[0], manifold.pointY[0]})) < kSamePoint)
                continue;
            // On the reference face itself, so that both points lie on one line along it.
            manifold.pointX[manifold.count] = point.x - separation * normal.x;
            manifold.pointY[manifold.count] = point.y - separation * normal.y;
            manifold.gap[manifold.count] = separation;
            ++manifold.count;
        }
        manifold.normalX = carReference ? normal.x : -normal.x;
        manifold.normalY = carReference ? normal.y : -normal.y;
        return manifold;
    }

    QuasistaticPush solveQuasistaticPush(const BlockContactManifold &contact, double blockX, double blockY,
                                         const RigidMotion &pusher, double friction, double limitSurfaceRadius,
                                         double duration)
    {
        QuasistaticPush push;
        if (contact.count > 0)
            push = ModeSolver(contact, blockX, blockY, pusher, friction, limitSurfaceRadius, duration).solve();
        push.block.x = blockX;
        push.block.y = blockY;
        return push;
    }

    Pose2 integrateRigidMotion(const Pose2 &pose, const RigidMotion &motion, double duration)
    {
        const double turn = motion.omega * duration;
        if (std::fabs(turn) < 1e-12)
            return {pose.x + motion.vx * duration, pose.y + motion.vy * duration, normalizeAngle(pose.yaw + turn)};
        // Rotate about the instantaneous centre of rotation.
        const double centreX = pose.x - motion.vy / motion.omega;
        const double centreY = pose.y + motion.vx / motion.omega;
        const double c = std::cos(turn);
        const double s = std::sin(turn);
        const double dx = pose.x - centreX;
        const double dy = pose.y - centreY;
        return {centreX + c * dx - s * dy, centreY + s * dx + c * dy, normalizeAngle(pose.yaw + turn)};
    }
}  // namespace ompl_pushr
