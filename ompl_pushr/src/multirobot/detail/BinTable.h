#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_BIN_TABLE_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_BIN_TABLE_H

#include <cstdint>
#include <limits>
#include <vector>

namespace ompl_pushr::detail
{
    /** \brief The hybrid A* bookkeeping per closed-set cell, in an open-addressing hash table (linear
        probing, power-of-two capacity, no deletions): the best cost-to-come seen and whether the cell
        is closed. Flat storage keeps a low-level search to one allocation that can be reused. */
    class BinTable
    {
    public:
        struct Entry
        {
            std::uint64_t key;  ///< cell key + 1 (0 marks an empty slot)
            double bestCost;
            bool closed;
        };

        /** \brief The entry of \e key, created (cost +inf, open) if absent. */
        Entry &operator[](std::uint64_t key)
        {
            if ((size_ + 1) * 4 > slots_.size() * 3)
                grow();
            const std::uint64_t stored = key + 1;
            std::size_t slot = hash(stored) & mask_;
            while (true)
            {
                Entry &entry = slots_[slot];
                if (entry.key == stored)
                    return entry;
                if (entry.key == 0)
                {
                    entry = {stored, std::numeric_limits<double>::infinity(), false};
                    ++size_;
                    return entry;
                }
                slot = (slot + 1) & mask_;
            }
        }

        /** \brief The entry of \e key, or nullptr. */
        const Entry *find(std::uint64_t key) const
        {
            if (slots_.empty())
                return nullptr;
            const std::uint64_t stored = key + 1;
            std::size_t slot = hash(stored) & mask_;
            while (true)
            {
                const Entry &entry = slots_[slot];
                if (entry.key == stored)
                    return &entry;
                if (entry.key == 0)
                    return nullptr;
                slot = (slot + 1) & mask_;
            }
        }

        std::size_t size() const { return size_; }

        /** \brief Empties the table; keeps its storage unless it is larger than \e keepSlots. */
        void reset(std::size_t keepSlots)
        {
            if (slots_.size() > keepSlots)
            {
                std::vector<Entry>().swap(slots_);
                mask_ = 0;
            }
            else
                std::fill(slots_.begin(), slots_.end(), Entry{0, 0.0, false});
            size_ = 0;
        }

        std::size_t memoryBytes() const { return slots_.capacity() * sizeof(Entry); }

    private:
        static std::size_t hash(std::uint64_t x)
        {
            // splitmix64 finaliser: neighbouring cells land far apart.
            x ^= x >> 30;
            x *= 0xbf58476d1ce4e5b9ULL;
            x ^= x >> 27;
            x *= 0x94d049bb133111ebULL;
            x ^= x >> 31;
            return static_cast<std::size_t>(x);
        }

        void grow()
        {
            std::vector<Entry> old;
            old.swap(slots_);
            slots_.assign(old.empty() ? 1024 : old.size() * 2, Entry{0, 0.0, false});
            mask_ = slots_.size() - 1;
            size_ = 0;
            for (const Entry &entry : old)
                if (entry.key != 0)
                {
                    std::size_t slot = hash(entry.key) & mask_;
                    while (slots_[slot].key != 0)
                        slot = (slot + 1) & mask_;
                    slots_[slot] = entry;
                    ++size_;
                }
        }

        std::vector<Entry> slots_;
        std::size_t mask_{0};
        std::size_t size_{0};
    };
}  // namespace ompl_pushr::detail

#endif
