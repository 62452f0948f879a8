#ifndef OMPL_PUSHR_TESTS_CLI_CLI_TEST_SUPPORT_H
#define OMPL_PUSHR_TESTS_CLI_CLI_TEST_SUPPORT_H

// The CLI tests run build/bin/pushr as a user would: a subprocess with its own exit code, stdout and
// stderr, in a scratch directory that each test gets fresh and leaves behind empty.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/TestData.h"

namespace ompl_pushr::test
{
    namespace fs = std::filesystem;

    /** What one run of the pushr binary produced. */
    struct CommandRun
    {
        int exitCode{-1};
        std::string out;
        std::string err;

        /** stdout as one JSON object; throws (and so fails the test) on anything else. */
        nlohmann::json json() const { return nlohmann::json::parse(out); }
    };

    inline std::string readFile(const fs::path &path)
    {
        std::ifstream in(path);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    inline std::size_t lineCount(const std::string &text)
    {
        return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    }

    /** One argument for /bin/sh, taken literally whatever characters it holds. */
    inline std::string shellQuoted(const std::string &argument)
    {
        std::string result = "'";
        for (const char c : argument)
            result += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return result + "'";
    }

    /** Runs \e program with the arguments and no stdin; the output goes through two files in
        scratchDirectory, which are removed again so they never show up among a test's leftovers. */
    inline CommandRun runProgram(const std::string &program, const std::vector<std::string> &arguments,
                                 const fs::path &scratchDirectory)
    {
        std::string command = shellQuoted(program);
        for (const auto &argument : arguments)
            command += " " + shellQuoted(argument);
        const fs::path out = scratchDirectory / "stdout";
        const fs::path err = scratchDirectory / "stderr";
        command += " >" + shellQuoted(out.string()) + " 2>" + shellQuoted(err.string()) + " </dev/null";
        const int status = std::system(command.c_str());
        CommandRun result;
        result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        result.out = readFile(out);
        result.err = readFile(err);
        fs::remove(out);
        fs::remove(err);
        return result;
    }

    /** Runs build/bin/pushr with the arguments (runProgram()). */
    inline CommandRun runPushr(const std::vector<std::string> &arguments, const fs::path &scratchDirectory)
    {
        return runProgram(OMPL_PUSHR_BINARY_DIR "/bin/pushr", arguments, scratchDirectory);
    }

    /** A test of one pushr subcommand (or of bare pushr, with no subcommand), each test in its own
        temporary directory. */
    class PushrCommandTest : public ::testing::Test
    {
    protected:
        explicit PushrCommandTest(std::string subcommand = "") : subcommand_(std::move(subcommand)) {}

        void SetUp() override
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            // Test executables run in parallel under ctest; the pid and the test's full name keep them apart.
            directory_ = fs::temp_directory_path() / ("ompl_pushr_cli_" + std::to_string(::getpid()) + "_" +
                                                      info->test_suite_name() + "_" + info->name());
            fs::create_directories(directory_);
        }

        void TearDown() override { fs::remove_all(directory_); }

        /** Runs `pushr <subcommand> arguments...`. */
        CommandRun run(const std::vector<std::string> &arguments) const
        {
            std::vector<std::string> command;
            if (!subcommand_.empty())
                command.push_back(subcommand_);
            command.insert(command.end(), arguments.begin(), arguments.end());
            return runPushr(command, directory_);
        }

        /** The path of a file in the test directory. */
        std::string file(const std::string &name) const { return (directory_ / name).string(); }

        /** Writes a file into the test directory and returns its path. */
        std::string write(const std::string &name, const std::string &content) const
        {
            std::ofstream(file(name)) << content;
            return file(name);
        }

        /** Files the command left in the test directory. */
        std::vector<std::string> leftovers() const
        {
            std::vector<std::string> names;
            for (const auto &entry : fs::directory_iterator(directory_))
                names.push_back(entry.path().filename().string());
            return names;
        }

        fs::path directory_;

    private:
        std::string subcommand_;
    };
}  // namespace ompl_pushr::test

#endif
