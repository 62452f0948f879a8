#ifndef OMPL_PUSHR_IO_DETAIL_FILE_KIND_H
#define OMPL_PUSHR_IO_DETAIL_FILE_KIND_H

#include <sys/stat.h>

#include <string>

namespace ompl_pushr::detail
{
    /** \brief What a file of this mode is, as messages name it: "a folder", "a FIFO (named pipe)", ... */
    inline std::string fileKind(mode_t mode)
    {
        if (S_ISREG(mode))
            return "a regular file";
        if (S_ISDIR(mode))
            return "a folder";
        if (S_ISCHR(mode))
            return "a character device";
        if (S_ISBLK(mode))
            return "a block device";
        if (S_ISFIFO(mode))
            return "a FIFO (named pipe)";
        if (S_ISSOCK(mode))
            return "a socket";
        return "a special file";
    }
}  // namespace ompl_pushr::detail

#endif
