#ifndef OMPL_PUSHR_IO_INPUT_FILE_H
#define OMPL_PUSHR_IO_INPUT_FILE_H

#include <string>

namespace ompl_pushr
{
    /** \brief The whole text of an input file, read under the resource policy (io/ResourceLimits.h):
        the path must name a regular file (symbolic links are followed) of at most
        limits::kMaxInputFileBytes. Folders, devices (/dev/zero), FIFOs and sockets are refused
        before a byte is read, and a file that grows while it is read is cut off at the cap, so
        memory stays bounded whatever the path names. Throws InputError naming the file; \e what
        says what the file should be ("a scenario file"), for messages. */
    std::string readInputFile(const std::string &path, const std::string &what);
}  // namespace ompl_pushr

#endif
