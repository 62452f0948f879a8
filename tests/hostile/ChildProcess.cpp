#include "ChildProcess.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace ompl_pushr::hostile
{
    namespace
    {
        std::string readAll(const std::filesystem::path &path)
        {
            std::ifstream in(path, std::ios::binary);
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }

        /** In the child, between fork() and exec(): only async-signal-safe calls. */
        [[noreturn]] void execChild(const std::string &program, std::vector<char *> &argv, const char *directory,
                                    const char *outPath, const char *errPath, std::uintmax_t stackLimit)
        {
            const int in = ::open("/dev/null", O_RDONLY);
            const int out = ::open(outPath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
            const int err = ::open(errPath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (in < 0 || out < 0 || err < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0 ||
                ::chdir(directory) != 0)
                ::_exit(127);
            if (stackLimit != 0)
            {
                const struct rlimit limit
                {
                    static_cast<rlim_t>(stackLimit), static_cast<rlim_t>(stackLimit)
                };
                ::setrlimit(RLIMIT_STACK, &limit);
            }
            // Signals the parent ignores (ctest may) would stay ignored across exec.
            ::signal(SIGINT, SIG_DFL);
            ::signal(SIGTERM, SIG_DFL);
            ::execv(program.c_str(), argv.data());
            ::_exit(127);
        }
    }  // namespace

    ChildRun runChild(const std::string &program, const std::vector<std::string> &arguments,
                      const std::filesystem::path &workingDirectory, const std::filesystem::path &captureDirectory,
                      const ChildOptions &options)
    {
        const std::string outPath = (captureDirectory / "stdout").string();
        const std::string errPath = (captureDirectory / "stderr").string();
        const std::string directory = workingDirectory.string();
        std::vector<std::string> words{program};
        words.insert(words.end(), arguments.begin(), arguments.end());
        std::vector<char *> argv;
        for (std::string &word : words)
            argv.push_back(word.data());
        argv.push_back(nullptr);

        using Clock = std::chrono::steady_clock;
        const Clock::time_point started = Clock::now();
        const pid_t pid = ::fork();
        if (pid < 0)
            throw std::runtime_error("runChild: fork failed");
        if (pid == 0)
            execChild(program, argv, directory.c_str(), outPath.c_str(), errPath.c_str(), options.stackLimitBytes);

        ChildRun run;
        bool signalled = false;
        int status = 0;
        struct rusage usage
        {
        };
        while (true)
        {
            const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
            if (done == pid)
                break;
            const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
            if (!signalled && options.signalAfterSeconds >= 0.0 && elapsed >= options.signalAfterSeconds)
            {
                ::kill(pid, options.signal);
                signalled = true;
            }
            if (elapsed >= options.timeoutSeconds && !run.timedOut)
            {
                ::kill(pid, SIGKILL);
                run.timedOut = true;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        run.wallSeconds = std::chrono::duration<double>(Clock::now() - started).count();
        run.peakKilobytes = usage.ru_maxrss;
        run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        run.out = readAll(outPath);
        run.err = readAll(errPath);
        std::filesystem::remove(outPath);
        std::filesystem::remove(errPath);
        return run;
    }
}  // namespace ompl_pushr::hostile
