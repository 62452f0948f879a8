// Every hostile command line of the catalogue (HostileCases.cpp) against the pushr binary: the documented
// exit code, a message of one to three lines, nothing destroyed and no temporary left behind. CTest's
// TIMEOUT catches a hang; nothing here asserts a time (benchmarks/hostile_input prints them).
#include <unistd.h>

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

#include "hostile/HostileCases.h"
#include "support/TestData.h"

using namespace ompl_pushr::hostile;

namespace
{
    std::size_t nonEmptyLines(const std::string &text)
    {
        std::istringstream in(text);
        std::size_t count = 0;
        for (std::string line; std::getline(in, line);)
            count += line.find_first_not_of(" \t\r") != std::string::npos ? 1 : 0;
        return count;
    }

    class HostileCommand : public ::testing::TestWithParam<HostileCase>
    {
    protected:
        void SetUp() override
        {
            // Test executables run in parallel under ctest; the pid and the case keep their folders apart.
            root_ = fs::temp_directory_path() /
                    ("ompl_pushr_hostile_" + std::to_string(::getpid()) + "_" + GetParam().name);
            fs::remove_all(root_);
            fs::create_directories(root_ / "case");
        }

        void TearDown() override
        {
            std::error_code error;
            fs::permissions(root_ / "case", fs::perms::owner_all, fs::perm_options::add, error);
            fs::remove_all(root_, error);
        }

        fs::path root_;
    };
}  // namespace

TEST_P(HostileCommand, EndsWithTheDocumentedCodeAndMessage)
{
    const HostileCase &hostileCase = GetParam();
    const fs::path dir = root_ / "case";
    if (!hostileCase.prepare(dir))
        GTEST_SKIP() << "cannot set up " << hostileCase.name << " here (needs root?)";
    const CaseEnvironment environment{OMPL_PUSHR_PUSHR_EXECUTABLE, ompl_pushr::test::sourceDir() + "/data/scenarios"};

    const ChildRun run = runCase(hostileCase, dir, root_, environment);
    const std::string context = commandLine(hostileCase) + "\nstderr:\n" + run.err;

    ASSERT_FALSE(run.timedOut) << context;
    EXPECT_NE(std::find(hostileCase.exitCodes.begin(), hostileCase.exitCodes.end(), run.exitCode),
              hostileCase.exitCodes.end())
        << "exit " << run.exitCode << "\n"
        << context;
    const bool onStdout = hostileCase.message.rfind("stdout:", 0) == 0;
    const std::string message = onStdout ? hostileCase.message.substr(7) : hostileCase.message;
    EXPECT_NE((onStdout ? run.out : run.err).find(message), std::string::npos) << "expected \"" << message << "\"\n"
                                                                               << context << "\nstdout:\n"
                                                                               << run.out.substr(0, 2000);
    if (run.exitCode == 1 || run.exitCode == 2)
    {
        EXPECT_GE(nonEmptyLines(run.err), 1u) << context;
        EXPECT_LE(nonEmptyLines(run.err), 3u) << context;
    }
    EXPECT_EQ(hostileCase.check(dir, run), "") << context;
    EXPECT_EQ(leftoverTemporaries(dir), std::vector<std::string>{}) << context;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, HostileCommand, ::testing::ValuesIn(hostileCases()),
                         [](const ::testing::TestParamInfo<HostileCase> &info) { return info.param.name; });
