#include "RosProcesses.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char **environ;

namespace ompl_pushr::ros_testing
{
    namespace
    {
        sockaddr_in loopback(int port)
        {
            sockaddr_in address{};
            address.sin_family = AF_INET;
            address.sin_port = htons(static_cast<uint16_t>(port));
            address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
            return address;
        }

        bool accepts(int port)
        {
            const int fd = socket(AF_INET, SOCK_STREAM, 0);
            if (fd < 0)
                return false;
            const sockaddr_in address = loopback(port);
            const bool ok = connect(fd, reinterpret_cast<const sockaddr *>(&address), sizeof address) == 0;
            close(fd);
            return ok;
        }

        bool onPath(const std::string &program)
        {
            const char *path = std::getenv("PATH");
            std::stringstream folders(path ? path : "");
            for (std::string folder; std::getline(folders, folder, ':');)
                if (!folder.empty() && access((folder + "/" + program).c_str(), X_OK) == 0)
                    return true;
            return false;
        }
    }  // namespace

    int freeLoopbackPort()
    {
        const int fd = socket(AF_INET, SOCK_STREAM, 0);
        if (fd < 0)
            throw std::runtime_error("freeLoopbackPort: no socket");
        sockaddr_in address = loopback(0);
        socklen_t length = sizeof address;
        if (bind(fd, reinterpret_cast<sockaddr *>(&address), sizeof address) != 0 ||
            getsockname(fd, reinterpret_cast<sockaddr *>(&address), &length) != 0)
        {
            close(fd);
            throw std::runtime_error("freeLoopbackPort: cannot bind to 127.0.0.1");
        }
        close(fd);
        return ntohs(address.sin_port);
    }

    bool rosToolsAvailable(std::string *why)
    {
        for (const char *program : {"rosmaster"})
            if (!onPath(program))
            {
                *why = std::string(program) + " is not installed (Debian package ros-core)";
                return false;
            }
        return true;
    }

    ChildProcess::ChildProcess(const std::string &program, const std::vector<std::string> &arguments,
                               const std::map<std::string, std::string> &environment, const std::filesystem::path &log)
        : log_(log)
    {
        std::vector<std::string> variables;
        for (char **entry = environ; *entry; ++entry)
        {
            const std::string variable = *entry;
            if (!environment.count(variable.substr(0, variable.find('='))))
                variables.push_back(variable);
        }
        for (const auto &[name, value] : environment)
            variables.push_back(name + "=" + value);
        std::vector<char *> envp, argv;
        for (std::string &variable : variables)
            envp.push_back(variable.data());
        envp.push_back(nullptr);
        std::vector<std::string> words{program};
        words.insert(words.end(), arguments.begin(), arguments.end());
        for (std::string &word : words)
            argv.push_back(word.data());
        argv.push_back(nullptr);

        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
        posix_spawnattr_t attributes;
        posix_spawnattr_init(&attributes);
        posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
        posix_spawnattr_setpgroup(&attributes, 0);
        const int error = posix_spawnp(&pid_, program.c_str(), &actions, &attributes, argv.data(), envp.data());
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attributes);
        if (error != 0)
            throw std::runtime_error("cannot start " + program + ": " + std::strerror(error));
    }

    ChildProcess::~ChildProcess()
    {
        stop();
    }

    void ChildProcess::reap(int status)
    {
        exitCode_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }

    bool ChildProcess::running()
    {
        if (exitCode_ >= 0)
            return false;
        int status = 0;
        if (waitpid(pid_, &status, WNOHANG) == pid_)
        {
            reap(status);
            return false;
        }
        return true;
    }

    int ChildProcess::stop(double graceSeconds)
    {
        if (!running())
            return exitCode_;
        kill(pid_, SIGINT);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(graceSeconds);
        while (running() && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (running())
        {
            kill(-pid_, SIGKILL);  // its own process group: the child and anything it started
            int status = 0;
            if (waitpid(pid_, &status, 0) == pid_)
                reap(status);
        }
        return exitCode_;
    }

    std::string ChildProcess::log() const
    {
        std::ifstream in(log_);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    RosMaster::RosMaster(const std::filesystem::path &folder) : folder_(folder)
    {
        std::filesystem::create_directories(folder_ / "ros_home");
        // Another process may take the port between the probe and the bind: try a few.
        for (int attempt = 0; attempt < 5; ++attempt)
        {
            const int port = freeLoopbackPort();
            uri_ = "http://127.0.0.1:" + std::to_string(port) + "/";
            process_ = std::make_unique<ChildProcess>("rosmaster",
                                                      std::vector<std::string>{"--core", "-p", std::to_string(port)},
                                                      environment(), folder_ / "rosmaster.log");
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
            while (process_->running() && std::chrono::steady_clock::now() < deadline)
            {
                if (accepts(port))
                    return;
                std::this_thread::sleep_for(std::chrono::milliseconds(50));
            }
            process_->stop();
        }
        throw std::runtime_error("rosmaster did not start: " + process_->log());
    }

    RosMaster::~RosMaster()
    {
        process_->stop();
    }

    std::map<std::string, std::string> RosMaster::environment() const
    {
        return {{"ROS_MASTER_URI", uri_},
                {"ROS_IP", "127.0.0.1"},
                {"ROS_HOSTNAME", "127.0.0.1"},
                {"ROS_HOME", (folder_ / "ros_home").string()},
                {"ROS_LOG_DIR", (folder_ / "ros_home").string()}};
    }

    void RosMaster::exportEnvironment() const
    {
        for (const auto &[name, value] : environment())
            setenv(name.c_str(), value.c_str(), 1);
    }

    std::unique_ptr<ChildProcess> RosMaster::startNode(const std::string &name, const std::string &program,
                                                       const std::vector<std::string> &arguments) const
    {
        return std::make_unique<ChildProcess>(program, arguments, environment(), folder_ / (name + ".log"));
    }
}  // namespace ompl_pushr::ros_testing
