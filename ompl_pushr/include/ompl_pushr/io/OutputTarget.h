#ifndef OMPL_PUSHR_IO_OUTPUT_TARGET_H
#define OMPL_PUSHR_IO_OUTPUT_TARGET_H

#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_pushr
{
    /** \brief What an output option names. */
    enum class OutputKind
    {
        File,   ///< a file, written whole or not at all (AtomicFileWriter)
        Folder  ///< a folder the command fills (created if missing, inside an existing one)
    };

    /** \brief One output of a command as its command line gives it. */
    struct OutputTarget
    {
        std::string option;  ///< "--output", for messages
        std::string path;
        OutputKind kind{OutputKind::File};
    };

    /** \brief An output path that cannot be used as given: the command line must change (pushr exits 2).
        what() is one line, "OPTION PATH: PROBLEM". */
    class OutputTargetError : public std::runtime_error
    {
    public:
        OutputTargetError(const std::string &option, const std::string &path, const std::string &problem);
    };

    /** \brief How a file output will be written. */
    enum class OutputMode
    {
        Replace,  ///< a temporary beside the file, renamed over it on commit
        InPlace   ///< opened and appended to as it is: character devices (/dev/null) and standard streams
    };

    /** \brief Where writing a file output ends up. */
    struct ResolvedOutput
    {
        /** \brief The file that is written: symbolic links followed (the link itself stays), or the path
            as given for a standard stream. */
        std::string path;
        OutputMode mode{OutputMode::Replace};
        /** \brief For a standard stream, the process's descriptor it names (1 for /dev/stdout), written
            through directly so that the output and what the process prints share one file offset;
            -1 otherwise. */
        int descriptor{-1};
    };

    /** \brief Resolves a file output and checks that it can be written without destroying anything:
        - symbolic links are followed, so the file a link points to is replaced and the link kept;
        - a character device (/dev/null, a terminal) and the standard streams (/dev/stdout, /dev/stderr,
          /dev/fd/N, /proc/self/fd/N) are written in place, never replaced;
        - an empty path, a folder, a FIFO, a socket or a block device, a read-only file (no write
          permission bit, whoever runs the command) and a path in a folder that does not exist or
          cannot be written are refused.
        Throws OutputTargetError (naming \e option) on a refusal. */
    ResolvedOutput resolveOutputFile(const std::string &path, const std::string &option = "output");

    /** \brief Checks every output of one command before it does any work: each output against its kind
        (resolveOutputFile() for files; a folder output must be a writable folder, or a missing one
        inside a writable folder), and that no output is one of \e inputs or another output of the same
        command (compared by device and inode, or by resolved path for files that do not exist yet;
        character devices and standard streams may repeat). Throws OutputTargetError. */
    void checkOutputTargets(const std::vector<OutputTarget> &outputs, const std::vector<std::string> &inputs);
}  // namespace ompl_pushr

#endif
