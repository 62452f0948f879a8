#include "TemporaryRegistry.h"

#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstring>

namespace ompl_pushr::detail
{
    namespace
    {
        constexpr int kSlots = 64;

        enum SlotState : int
        {
            kFree = 0,
            kFilling = 1,  ///< claimed, path being copied: not yet visible to the handler
            kLive = 2
        };

        struct Slot
        {
            std::atomic<int> state{kFree};
            char path[PATH_MAX];
        };

        Slot slots[kSlots];
        static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");
    }  // namespace

    int registerTemporary(const char *path)
    {
        if (std::strlen(path) >= PATH_MAX)
            return -1;
        for (int i = 0; i < kSlots; ++i)
        {
            int expected = kFree;
            if (!slots[i].state.compare_exchange_strong(expected, kFilling))
                continue;
            std::strcpy(slots[i].path, path);
            slots[i].state.store(kLive, std::memory_order_release);
            return i;
        }
        return -1;
    }

    void unregisterTemporary(int slot)
    {
        if (slot >= 0 && slot < kSlots)
            slots[slot].state.store(kFree, std::memory_order_release);
    }

    void unlinkLiveTemporaries()
    {
        // A temporary renamed just before the signal no longer exists; unlink() then fails harmlessly.
        for (Slot &slot : slots)
            if (slot.state.load(std::memory_order_acquire) == kLive)
                ::unlink(slot.path);
    }
}  // namespace ompl_pushr::detail
