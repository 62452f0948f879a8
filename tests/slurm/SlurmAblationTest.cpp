// scripts/slurm/ablation.sbatch on a real, private one-node Slurm cluster (munged, slurmctld, slurmd on
// localhost with their own slurm.conf in a temporary folder): the job array of shards and the dependent
// merge job write the study a single run with the same seed writes.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "cli/CliTestSupport.h"
#include "support/TestData.h"

namespace fs = std::filesystem;

namespace
{
    bool onPath(const std::string &program)
    {
        return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
    }

    int shell(const std::string &command)
    {
        const int status = std::system(command.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    std::string quoted(const fs::path &path)
    {
        return ompl_pushr::test::shellQuoted(path.string());
    }

    std::string readPid(const fs::path &file)
    {
        std::ifstream in(file);
        std::string pid;
        in >> pid;
        return pid;
    }

    /** The cluster: started in SetUp, every daemon it started stopped in TearDown. */
    class SlurmCluster : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            for (const char *program : {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo"})
                if (!onPath(program))
                    GTEST_SKIP() << "Slurm is not installed (no " << program
                                 << " on PATH): install Debian's slurm-wlm and munge to run this test";
            if (::geteuid() != 0)
                GTEST_SKIP() << "the private Slurm cluster needs root (slurmd runs jobs as their user)";
            folder_ = fs::temp_directory_path() / ("ompl_pushr_slurm_" + std::to_string(::getpid()));
            fs::remove_all(folder_);
            fs::create_directories(folder_ / "state");
            fs::create_directories(folder_ / "spool");
            fs::permissions(folder_, fs::perms::owner_all);
            const fs::path key = folder_ / "munge.key";
            ASSERT_EQ(shell("mungekey --create --keyfile=" + quoted(key) + " && chmod 0400 " + quoted(key)), 0);
            ASSERT_EQ(shell("munged --force --socket=" + quoted(folder_ / "sock") + " --key-file=" + quoted(key) +
                            " --pid-file=" + quoted(folder_ / "munged.pid") + " --log-file=" +
                            quoted(folder_ / "munged.log") + " --seed-file=" + quoted(folder_ / "seed")),
                      0);
            mungeStarted_ = true;

            char host[256] = {};
            ::gethostname(host, sizeof host - 1);
            // Ports apart for test runs in parallel on one machine.
            const int port = 17000 + 2 * static_cast<int>(::getpid() % 400);
            std::ofstream conf(folder_ / "slurm.conf");
            const std::string f = folder_.string();
            conf << "ClusterName=pushrtest\nSlurmctldHost=" << host << "\nSlurmctldPort=" << port
                 << "\nSlurmdPort=" << port + 1 << "\nAuthType=auth/munge\nAuthInfo=socket=" << f
                 << "/sock\nCredType=cred/munge\nStateSaveLocation=" << f << "/state\nSlurmdSpoolDir=" << f
                 << "/spool\nSlurmctldPidFile=" << f << "/ctld.pid\nSlurmdPidFile=" << f
                 << "/d.pid\nSlurmctldLogFile=" << f << "/ctld.log\nSlurmdLogFile=" << f
                 << "/d.log\nProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSelectType=select/cons_tres\n"
                 << "MpiDefault=none\nMailProg=/bin/true\nSlurmUser=root\nReturnToService=2\n"
                 << "NodeName=" << host << " CPUs=2 RealMemory=2000 State=UNKNOWN\n"
                 << "PartitionName=debug Nodes=" << host << " Default=YES MaxTime=INFINITE State=UP\n";
            conf.close();
            environment_ = "SLURM_CONF=" + quoted(folder_ / "slurm.conf") + " ";
            ASSERT_EQ(shell(environment_ + "slurmctld -f " + quoted(folder_ / "slurm.conf")), 0);
            ctldStarted_ = true;
            ASSERT_EQ(shell(environment_ + "slurmd -f " + quoted(folder_ / "slurm.conf")), 0);
            slurmdStarted_ = true;
            ASSERT_TRUE(waitFor([&] { return shell(environment_ + "sinfo -h -o %T 2>/dev/null | grep -q idle") == 0; }))
                << "the node never became idle; see " << folder_;
        }

        void TearDown() override
        {
            for (const auto &[started, pidFile] :
                 {std::pair{ctldStarted_, folder_ / "ctld.pid"}, std::pair{slurmdStarted_, folder_ / "d.pid"}})
            {
                const std::string pid = started ? readPid(pidFile) : "";
                if (!pid.empty())
                    shell("kill " + pid + " 2>/dev/null");
            }
            if (mungeStarted_)
                shell("munged --stop --socket=" + quoted(folder_ / "sock") + " >/dev/null 2>&1");
            // The daemons are gone before their folder is.
            std::this_thread::sleep_for(std::chrono::seconds(1));
            if (!folder_.empty() && !HasFailure())
                fs::remove_all(folder_);
        }

        template <typename Condition>
        static bool waitFor(Condition condition, int seconds = 60)
        {
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
            while (std::chrono::steady_clock::now() < deadline)
            {
                if (condition())
                    return true;
                std::this_thread::sleep_for(std::chrono::milliseconds(500));
            }
            return false;
        }

        fs::path folder_;
        std::string environment_;
        bool mungeStarted_{false};
        bool ctldStarted_{false};
        bool slurmdStarted_{false};
    };
}  // namespace

TEST_F(SlurmCluster, TheShardedStudyEqualsASingleRun)
{
    const fs::path scenarios = folder_ / "scenarios";
    fs::create_directories(scenarios);
    fs::copy_file(ompl_pushr::test::scenarioFile("ex1"), scenarios / "ex1.yaml");
    const std::string pushr = OMPL_PUSHR_BINARY_DIR "/bin/pushr";
    const std::string settings = "PUSHR=" + ompl_pushr::test::shellQuoted(pushr) +
                                 " TRIALS=3 SEED=4 ALGORITHMS=gp,ta-lc ABLATION_ARGS=--no-figures ";
    const fs::path out = folder_ / "study";
    const std::string script = ompl_pushr::test::sourceDir() + "/scripts/slurm/ablation.sbatch";
    ASSERT_EQ(shell(environment_ + settings + "bash " + ompl_pushr::test::shellQuoted(script) + " " +
                    quoted(scenarios) + " " + quoted(out) + " 3 > " + quoted(folder_ / "submitted")),
              0);
    // Done once the queue is empty (the merge job ran or was cancelled because a shard failed).
    ASSERT_TRUE(waitFor([&] { return shell(environment_ + "squeue -h | grep -q .") != 0; }, 180))
        << "the jobs never finished; see " << folder_;
    ASSERT_TRUE(fs::exists(out / "results.csv"))
        << "the merge job wrote nothing: " << ompl_pushr::test::readFile(out / "merge.out");
    EXPECT_EQ(ompl_pushr::test::lineCount(ompl_pushr::test::readFile(folder_ / "submitted")), 2u);
    for (int shard = 1; shard <= 3; ++shard)
        EXPECT_TRUE(fs::exists(out / "shards" / std::to_string(shard) / "trials.csv")) << shard;

    const fs::path single = folder_ / "single";
    ASSERT_EQ(
        shell(ompl_pushr::test::shellQuoted(pushr) + " ablation " + quoted(scenarios) +
              " --trials 3 --seed 4 --algorithms gp,ta-lc --no-figures --out " + quoted(single) + " >/dev/null 2>&1"),
        0);
    for (const char *name :
         {"results.csv", "trials.csv", "table1_success.md", "table2_makespan.csv", "table3_min_distance.md"})
        EXPECT_EQ(ompl_pushr::test::readFile(out / name), ompl_pushr::test::readFile(single / name)) << name;
}
