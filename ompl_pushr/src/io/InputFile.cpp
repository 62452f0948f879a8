#include "ompl_pushr/io/InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "detail/FileKind.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/ResourceLimits.h"

namespace ompl_pushr
{
    namespace
    {
        std::string tooLarge(const std::string &what)
        {
            return "too large for " + what + ": the limit is " + std::to_string(limits::kMaxInputFileBytes) + " bytes";
        }

        /** Closes the descriptor on every way out. */
        struct Descriptor
        {
            int fd;
            ~Descriptor()
            {
                if (fd >= 0)
                    ::close(fd);
            }
        };
    }  // namespace

    std::string readInputFile(const std::string &path, const std::string &what)
    {
        if (path.empty())
            throw InputError("<empty path>", "", "no file given; expected " + what);
        struct stat status
        {
        };
        if (::stat(path.c_str(), &status) != 0)
            throw InputError(
                path, "",
                errno == ENOENT ? std::string("no such file") : std::string("cannot be read: ") + std::strerror(errno));
        const auto refuse = [&](mode_t mode)
        {
            if (!S_ISREG(mode))
                throw InputError(path, "", "is " + detail::fileKind(mode) + ", not " + what);
        };
        refuse(status.st_mode);
        if (static_cast<std::uintmax_t>(status.st_size) > limits::kMaxInputFileBytes)
            throw InputError(path, "", tooLarge(what), std::to_string(status.st_size) + " bytes");

        // O_NONBLOCK: should the path have become a FIFO since stat(), opening it must not wait for
        // a writer; fstat() below then refuses it.
        Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
        if (file.fd < 0)
            throw InputError(path, "", std::string("cannot be opened: ") + std::strerror(errno));
        if (::fstat(file.fd, &status) != 0)
            throw InputError(path, "", std::string("cannot be read: ") + std::strerror(errno));
        refuse(status.st_mode);

        std::string text;
        char buffer[1 << 16];
        while (true)
        {
            const ssize_t got = ::read(file.fd, buffer, sizeof buffer);
            if (got < 0 && errno == EINTR)
                continue;
            if (got < 0)
                throw InputError(path, "", std::string("cannot be read: ") + std::strerror(errno));
            if (got == 0)
                return text;
            if (text.size() + static_cast<std::size_t>(got) > limits::kMaxInputFileBytes)
                throw InputError(path, "", tooLarge(what), "more than the limit");
            text.append(buffer, static_cast<std::size_t>(got));
        }
    }
}  // namespace ompl_pushr
