#ifndef OMPL_PUSHR_IO_DETAIL_TEMPORARY_REGISTRY_H
#define OMPL_PUSHR_IO_DETAIL_TEMPORARY_REGISTRY_H

// The temporaries AtomicFileWriter has open, kept where a signal handler can reach them without
// allocating or locking: a fixed table of paths with atomic slot states. Private to the io library.
namespace ompl_pushr::detail
{
    /** \brief Records a live temporary; returns its slot, or -1 when the table is full (the writer still
        removes it itself, only a signal would leave it behind). */
    int registerTemporary(const char *path);

    /** \brief Forgets a slot once its temporary is renamed or removed (-1 is ignored). */
    void unregisterTemporary(int slot);

    /** \brief Unlinks every live temporary; async-signal-safe. */
    void unlinkLiveTemporaries();
}  // namespace ompl_pushr::detail

#endif
