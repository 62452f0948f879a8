#ifndef OMPL_PUSHR_HW_BRIDGE_TESTING_ROS_PROCESSES_H
#define OMPL_PUSHR_HW_BRIDGE_TESTING_ROS_PROCESSES_H

// The processes of the bridge's ROS tests and latency benchmark: a rosmaster of their own on a free loopback
// port and the nodes under test, each started here and stopped (SIGINT, then SIGKILL) by its owner.
#include <sys/types.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ompl_pushr::ros_testing
{
    /** \brief A port on 127.0.0.1 that was free a moment ago (the kernel's pick). */
    int freeLoopbackPort();

    /** \brief Whether the ROS 1 programs the tests start are installed; if not, \e why names the missing one. */
    bool rosToolsAvailable(std::string *why);

    /** \brief One child process: its own process group, standard input from /dev/null, standard output and
        error into a log file, the parent's environment with \e environment on top. */
    class ChildProcess
    {
    public:
        ChildProcess(const std::string &program, const std::vector<std::string> &arguments,
                     const std::map<std::string, std::string> &environment, const std::filesystem::path &log);
        ~ChildProcess();
        ChildProcess(const ChildProcess &) = delete;
        ChildProcess &operator=(const ChildProcess &) = delete;

        /** \brief Whether it still runs (reaps it if not). */
        bool running();

        /** \brief SIGINT, up to \e graceSeconds for it to end, then SIGKILL; returns the exit status (128 +
            signal if a signal ended it). Idempotent. */
        int stop(double graceSeconds = 5.0);

        /** \brief The exit status once it has ended (-1 while running). */
        int exitCode() const { return exitCode_; }

        /** \brief What it wrote so far. */
        std::string log() const;

        pid_t pid() const { return pid_; }

    private:
        void reap(int status);

        std::filesystem::path log_;
        pid_t pid_{-1};
        int exitCode_{-1};
    };

    /** \brief A rosmaster (with no rosout) on a free loopback port, with a scratch folder for the ROS logs. The
        constructor returns once the master accepts connections (or throws std::runtime_error). */
    class RosMaster
    {
    public:
        explicit RosMaster(const std::filesystem::path &folder);
        ~RosMaster();

        /** \brief "http://127.0.0.1:PORT/". */
        const std::string &uri() const { return uri_; }

        /** \brief ROS_MASTER_URI, ROS_IP, ROS_HOME and ROS_LOG_DIR for this master: the environment of every
            process that talks to it (the test's own too: see exportEnvironment()). */
        std::map<std::string, std::string> environment() const;

        /** \brief Sets environment() in this process (before ros::init()). */
        void exportEnvironment() const;

        /** \brief Starts a node of ours under this master, logging into the scratch folder as NAME.log. */
        std::unique_ptr<ChildProcess> startNode(const std::string &name, const std::string &program,
                                                const std::vector<std::string> &arguments) const;

        const std::filesystem::path &folder() const { return folder_; }

    private:
        std::filesystem::path folder_;
        std::string uri_;
        std::unique_ptr<ChildProcess> process_;
    };
}  // namespace ompl_pushr::ros_testing

#endif
