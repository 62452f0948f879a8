#ifndef OMPL_PUSHR_IO_ATOMIC_FILE_WRITER_H
#define OMPL_PUSHR_IO_ATOMIC_FILE_WRITER_H

#include <fstream>
#include <sstream>
#include <string>

#include "ompl_pushr/io/OutputTarget.h"

namespace ompl_pushr
{
    /** \brief Writes a file so that readers never see a partial one and nothing else is destroyed.

        Where the output goes is resolveOutputFile()'s answer: a symbolic link is followed (the file
        it points to is replaced, the link stays), a character device such as /dev/null or a standard
        stream (/dev/stdout) is written in place, and FIFOs, folders and read-only files are refused
        with OutputTargetError; a standard stream is written through the process's own descriptor, so
        the content lands after what the process printed there before. A regular file is written to a temporary beside
       it with a unique name (created exclusively, so two writers never share one), which commit() renames over the
       file, keeping the file's permissions. A writer destroyed without commit() (an exception, a failed run) removes
       its temporary and leaves no output behind; after removeTemporariesOnSignals(), so does a SIGINT or SIGTERM. */
    class AtomicFileWriter
    {
    public:
        /** \brief Throws OutputTargetError if \e path may not be written (see resolveOutputFile()), and
            std::runtime_error naming the file if the temporary cannot be created. */
        explicit AtomicFileWriter(std::string path);
        ~AtomicFileWriter();
        AtomicFileWriter(const AtomicFileWriter &) = delete;
        AtomicFileWriter &operator=(const AtomicFileWriter &) = delete;

        /** \brief The stream to write the content to. */
        std::ostream &stream() { return *out_; }

        /** \brief Flushes, closes and renames the temporary onto the target; throws std::runtime_error
            naming the file if any step fails. */
        void commit();

        /** \brief The path as given. */
        const std::string &path() const { return path_; }

    private:
        void discardTemporary();
        void writeInPlace();

        std::string path_;
        ResolvedOutput target_;
        std::string temporaryPath_;
        int registrySlot_{-1};
        std::ofstream file_;          ///< the temporary
        std::ostringstream inPlace_;  ///< the content for a device or a stream, written by commit()
        std::ostream *out_{nullptr};
        bool committed_{false};
    };

    /** \brief Convenience: atomically replaces \e path with \e content. */
    void writeFileAtomically(const std::string &path, const std::string &content);

    /** \brief Installs handlers for SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGPIPE that remove every live
        AtomicFileWriter temporary and then let the signal take its course (the handler installed
        before, or the default action). Signals that were ignored stay ignored. For programs (the
        pushr CLI calls it first thing); a library never installs signal handlers on its own. */
    void removeTemporariesOnSignals();
}  // namespace ompl_pushr

#endif
