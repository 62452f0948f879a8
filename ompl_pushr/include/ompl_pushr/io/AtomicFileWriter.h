#ifndef OMPL_PUSHR_IO_ATOMIC_FILE_WRITER_H
#define OMPL_PUSHR_IO_ATOMIC_FILE_WRITER_H

#include <fstream>
#include <string>

namespace ompl_pushr
{
    /** \brief Writes a file so that readers never see a partial one: the content goes to a temporary
        file beside the target, which commit() renames over it. A writer destroyed without commit()
        (an exception, a failed run) removes its temporary and leaves no output behind. */
    class AtomicFileWriter
    {
    public:
        explicit AtomicFileWriter(std::string path);
        ~AtomicFileWriter();
        AtomicFileWriter(const AtomicFileWriter &) = delete;
        AtomicFileWriter &operator=(const AtomicFileWriter &) = delete;

        /** \brief The stream to write the content to. */
        std::ostream &stream() { return out_; }

        /** \brief Flushes, closes and renames the temporary onto the target; throws std::runtime_error
            naming the file if any step fails. */
        void commit();

        const std::string &path() const { return path_; }

    private:
        std::string path_;
        std::string temporaryPath_;
        std::ofstream out_;
        bool committed_{false};
    };

    /** \brief Convenience: atomically replaces \e path with \e content. */
    void writeFileAtomically(const std::string &path, const std::string &content);
}  // namespace ompl_pushr

#endif
