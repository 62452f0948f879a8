#include "ompl_pushr/io/AtomicFileWriter.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "detail/TemporaryRegistry.h"

namespace ompl_pushr
{
    namespace
    {
        namespace fs = std::filesystem;

        /** Keeps "." + name + ".tmp.XXXXXX" within the 255 bytes a file name may have. */
        constexpr std::size_t kMaxNameInTemporary = 200;

        /** The process umask, read without changing it (umask() itself is a set-and-get, racy with
            threads that create files). */
        mode_t currentUmask()
        {
            std::FILE *status = std::fopen("/proc/self/status", "r");
            unsigned value = 022;
            if (status != nullptr)
            {
                char line[256];
                while (std::fgets(line, sizeof line, status) != nullptr)
                    if (std::sscanf(line, "Umask: %o", &value) == 1)
                        break;
                std::fclose(status);
            }
            return static_cast<mode_t>(value);
        }

        /** The mode the output should end up with: the replaced file's, or what creating it would give. */
        mode_t outputMode(const std::string &target)
        {
            struct stat status
            {
            };
            if (::stat(target.c_str(), &status) == 0)
                return status.st_mode & 07777;
            return 0666 & ~currentUmask();
        }

        std::runtime_error writeError(const std::string &path, const std::string &what)
        {
            return std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
        }
    }  // namespace

    AtomicFileWriter::AtomicFileWriter(std::string path)
        : path_(std::move(path)), target_(resolveOutputFile(path_, "output"))
    {
        if (target_.mode == OutputMode::InPlace)
        {
            out_ = &inPlace_;  // written whole by commit(), never truncated or renamed over
            return;
        }
        out_ = &file_;
        const fs::path target(target_.path);
        const std::string name = target.filename().string().substr(0, kMaxNameInTemporary);
        std::string pattern = (target.parent_path() / ("." + name + ".tmp.XXXXXX")).string();
        std::vector<char> buffer(pattern.begin(), pattern.end());
        buffer.push_back('\0');
        const int fd = ::mkstemp(buffer.data());  // a fresh, exclusively created name
        if (fd < 0)
            throw writeError(path_, "cannot create a temporary file beside it");
        temporaryPath_ = buffer.data();
        registrySlot_ = detail::registerTemporary(temporaryPath_.c_str());
        const bool moded = ::fchmod(fd, outputMode(target_.path)) == 0;
        ::close(fd);
        if (moded)
            file_.open(temporaryPath_, std::ios::out | std::ios::trunc);
        if (!moded || !file_)
        {
            const std::runtime_error error = writeError(path_, "cannot write a temporary file beside it");
            discardTemporary();
            throw error;
        }
    }

    AtomicFileWriter::~AtomicFileWriter()
    {
        if (!committed_)
        {
            file_.close();
            discardTemporary();
        }
    }

    void AtomicFileWriter::discardTemporary()
    {
        if (temporaryPath_.empty())
            return;
        ::unlink(temporaryPath_.c_str());
        detail::unregisterTemporary(registrySlot_);
        registrySlot_ = -1;
        temporaryPath_.clear();
    }

    void AtomicFileWriter::writeInPlace()
    {
        // What the process printed to the stream so far goes first.
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        const int fd = target_.descriptor >= 0 ? target_.descriptor
                                               : ::open(target_.path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
        if (fd < 0)
            throw writeError(path_, "cannot open for writing");
        const std::string content = inPlace_.str();
        std::size_t done = 0;
        while (done < content.size())
        {
            const ssize_t wrote = ::write(fd, content.data() + done, content.size() - done);
            if (wrote < 0 && errno == EINTR)
                continue;
            if (wrote <= 0)
                break;
            done += static_cast<std::size_t>(wrote);
        }
        const int writeErrno = errno;
        if (target_.descriptor < 0)
            ::close(fd);
        errno = writeErrno;
        if (done < content.size())
            throw writeError(path_, "cannot write");
    }

    void AtomicFileWriter::commit()
    {
        if (target_.mode == OutputMode::InPlace)
        {
            writeInPlace();
            committed_ = true;
            return;
        }
        file_.flush();
        const bool written = static_cast<bool>(file_);
        file_.close();
        if (!written || std::rename(temporaryPath_.c_str(), target_.path.c_str()) != 0)
        {
            const std::runtime_error error = writeError(path_, "cannot write");
            discardTemporary();
            throw error;
        }
        detail::unregisterTemporary(registrySlot_);
        registrySlot_ = -1;
        temporaryPath_.clear();
        committed_ = true;
    }

    void writeFileAtomically(const std::string &path, const std::string &content)
    {
        AtomicFileWriter writer(path);
        writer.stream() << content;
        writer.commit();
    }

    namespace
    {
        constexpr int kCleanedSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};
        struct sigaction previousActions[NSIG];

        void removeTemporariesAndPassOn(int signal, siginfo_t *info, void *context)
        {
            detail::unlinkLiveTemporaries();
            const struct sigaction &previous = previousActions[signal];
            if ((previous.sa_flags & SA_SIGINFO) != 0 && previous.sa_sigaction != nullptr)
                return previous.sa_sigaction(signal, info, context);
            if ((previous.sa_flags & SA_SIGINFO) == 0 && previous.sa_handler != SIG_DFL &&
                previous.sa_handler != SIG_IGN)
                return previous.sa_handler(signal);
            // The default action: restore it and raise again; the signal is blocked while this handler
            // runs, so it is delivered (and ends the process) as soon as the handler returns.
            struct sigaction defaults
            {
            };
            defaults.sa_handler = SIG_DFL;
            sigemptyset(&defaults.sa_mask);
            ::sigaction(signal, &defaults, nullptr);
            ::raise(signal);
        }
    }  // namespace

    void removeTemporariesOnSignals()
    {
        static std::once_flag installed;
        std::call_once(installed,
                       []
                       {
                           for (const int signal : kCleanedSignals)
                           {
                               struct sigaction current
                               {
                               };
                               if (::sigaction(signal, nullptr, &current) != 0)
                                   continue;
                               if ((current.sa_flags & SA_SIGINFO) == 0 && current.sa_handler == SIG_IGN)
                                   continue;  // nohup and friends: stay ignored
                               previousActions[signal] = current;
                               struct sigaction handler
                               {
                               };
                               handler.sa_sigaction = removeTemporariesAndPassOn;
                               handler.sa_flags = SA_SIGINFO | SA_RESTART;
                               sigemptyset(&handler.sa_mask);
                               ::sigaction(signal, &handler, nullptr);
                           }
                       });
    }
}  // namespace ompl_pushr
