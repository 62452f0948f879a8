#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_POSE_CACHE_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_POSE_CACHE_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace ompl_pushr::detail
{
    /** \brief What one robot's low level learnt about an exact pose that does not depend on the
        constraints: the steering (Reeds-Shepp or Dubins) distance to the goal, and whether each
        primitive and the analytic shot from there stay clear of the static world.

        CBS replans a robot from the same start again and again, and the same primitive sequences give
        bit-identical poses, so most lookups of a replan hit: OMPL's Reeds-Shepp distance costs ~9 us
        and a swept obstacle check several. Fixed capacity, open addressing, keyed by the pose's bits;
        once three quarters full it takes no new poses (lookups keep working), which bounds its
        memory. It starts small and doubles up to its capacity; an entry pointer is valid until the next
        call of entry(). */
    class PoseCache
    {
    public:
        struct Entry
        {
            double steeringDistance;  ///< NaN until computed
            std::uint16_t known;      ///< bit p: primitive p's static check done; kShotBit: the shot's
            std::uint16_t clear;      ///< bit p: primitive p is clear of the static world; kShotBit: the shot
        };
        static constexpr std::uint16_t kShotBit = 1u << 15;

        /** \brief At most \e capacity slots (rounded down to a power of two, at least 1024). */
        explicit PoseCache(std::size_t capacity)
        {
            std::size_t slots = 1024;
            while (slots * 2 <= capacity)
                slots *= 2;
            capacity_ = slots;
        }

        /** \brief The entry of a pose, created if there is room; nullptr if absent and full. */
        Entry *entry(double x, double y, double yaw)
        {
            if (slots_.empty())
                slots_.assign(std::min<std::size_t>(1024, capacity_), Slot{{kEmpty, 0, 0}, emptyEntry()});
            const Key key = keyOf(x, y, yaw);
            Slot *free = find(key);
            if (free->key == key)
                return &free->entry;
            if ((size_ + 1) * 4 > slots_.size() * 3)
            {
                if (slots_.size() >= capacity_)
                    return nullptr;
                grow();
                free = find(key);
            }
            free->key = key;
            ++size_;
            return &free->entry;
        }

        /** \brief Forgets the static checks (the robot's static world changed); keeps the distances. */
        void forgetStaticChecks()
        {
            for (Slot &slot : slots_)
                slot.entry.known = slot.entry.clear = 0;
        }

        std::size_t memoryBytes() const { return slots_.capacity() * sizeof(Slot); }

    private:
        struct Key
        {
            std::uint64_t x, y, yaw;
            bool operator==(const Key &other) const { return x == other.x && y == other.y && yaw == other.yaw; }
        };
        struct Slot
        {
            Key key;
            Entry entry;
        };
        /** A NaN bit pattern no finite pose has: marks an empty slot. */
        static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);

        static Entry emptyEntry() { return {std::numeric_limits<double>::quiet_NaN(), 0, 0}; }

        /** The slot holding \e key, or the empty slot where it would go. */
        Slot *find(const Key &key)
        {
            for (std::size_t slot = hash(key) & (slots_.size() - 1);; slot = (slot + 1) & (slots_.size() - 1))
                if (slots_[slot].key == key || slots_[slot].key.x == kEmpty)
                    return &slots_[slot];
        }

        void grow()
        {
            std::vector<Slot> old(slots_.size() * 2, Slot{{kEmpty, 0, 0}, emptyEntry()});
            old.swap(slots_);
            for (const Slot &slot : old)
                if (slot.key.x != kEmpty)
                    *find(slot.key) = slot;
        }

        static Key keyOf(double x, double y, double yaw)
        {
            Key key;
            std::memcpy(&key.x, &x, sizeof(double));
            std::memcpy(&key.y, &y, sizeof(double));
            std::memcpy(&key.yaw, &yaw, sizeof(double));
            return key;
        }

        static std::size_t hash(const Key &key)
        {
            std::uint64_t h = key.x * 0x9e3779b97f4a7c15ULL;
            h ^= (key.y + 0x632be59bd9b4e019ULL) * 0xc2b2ae3d27d4eb4fULL;
            h ^= (key.yaw + 0x165667b19e3779f9ULL) * 0x27d4eb2f165667c5ULL;
            h ^= h >> 29;
            h *= 0xbf58476d1ce4e5b9ULL;
            h ^= h >> 32;
            return static_cast<std::size_t>(h);
        }

        std::vector<Slot> slots_;
        std::size_t capacity_{0};
        std::size_t size_{0};
    };
}  // namespace ompl_pushr::detail

#endif
