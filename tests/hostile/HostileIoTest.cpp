// The safe output and bounded input layer of the io library, in process: where AtomicFileWriter writes,
// what it keeps, what a signal leaves behind, and what readInputFile() refuses before reading.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"
#include "ompl_pushr/io/OutputTarget.h"
#include "ompl_pushr/io/ResourceLimits.h"

using namespace ompl_pushr;
namespace fs = std::filesystem;

namespace
{
    class IoLimits : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            dir_ = fs::temp_directory_path() / ("ompl_pushr_io_" + std::to_string(::getpid()) + "_" + info->name());
            fs::remove_all(dir_);
            fs::create_directories(dir_);
        }

        void TearDown() override { fs::remove_all(dir_); }

        std::string path(const std::string &name) const { return (dir_ / name).string(); }

        std::string read(const std::string &name) const
        {
            std::ifstream in(path(name));
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }

        std::vector<std::string> files() const
        {
            std::vector<std::string> names;
            for (const auto &entry : fs::directory_iterator(dir_))
                names.push_back(entry.path().filename().string());
            return names;
        }

        fs::path dir_;
    };
}  // namespace

TEST_F(IoLimits, TwoWritersOfOneFileHaveTheirOwnTemporaries)
{
    AtomicFileWriter first(path("k.json"));
    AtomicFileWriter second(path("k.json"));
    first.stream() << "first";
    second.stream() << "second";
    EXPECT_EQ(files().size(), 2u);  // two temporaries, neither the target
    first.commit();
    second.commit();
    EXPECT_EQ(read("k.json"), "second");
    EXPECT_EQ(files(), std::vector<std::string>{"k.json"});
}

TEST_F(IoLimits, ReplacingAFileKeepsItsPermissions)
{
    std::ofstream(path("plan.json")) << "old";
    fs::permissions(path("plan.json"), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    writeFileAtomically(path("plan.json"), "new");
    EXPECT_EQ(read("plan.json"), "new");
    EXPECT_EQ(fs::status(path("plan.json")).permissions(),
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST_F(IoLimits, AnUncommittedWriterLeavesNothing)
{
    {
        AtomicFileWriter writer(path("plan.json"));
        writer.stream() << "partial";
    }
    EXPECT_TRUE(files().empty());
}

TEST_F(IoLimits, ALinkToDevNullIsWrittenInPlace)
{
    fs::create_symlink("/dev/null", path("null"));
    const ResolvedOutput resolved = resolveOutputFile(path("null"), "--output");
    EXPECT_EQ(resolved.mode, OutputMode::InPlace);
    EXPECT_EQ(resolved.path, "/dev/null");
    writeFileAtomically(path("null"), "discarded");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(path("null"))));
    EXPECT_TRUE(fs::is_character_file(fs::status("/dev/null")));
    EXPECT_EQ(files(), std::vector<std::string>{"null"});
}

TEST_F(IoLimits, RefusedOutputsNameTheOptionAndTheProblem)
{
    ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0644), 0);
    try
    {
        resolveOutputFile(path("pipe"), "--svg");
        FAIL() << "a FIFO was accepted";
    }
    catch (const OutputTargetError &error)
    {
        EXPECT_NE(std::string(error.what()).find("--svg " + path("pipe") + ": is a FIFO"), std::string::npos)
            << error.what();
    }
    EXPECT_THROW(AtomicFileWriter(path("pipe")), OutputTargetError);
    EXPECT_THROW(resolveOutputFile("", "--output"), OutputTargetError);
    EXPECT_THROW(resolveOutputFile(dir_.string(), "--output"), OutputTargetError);
    EXPECT_THROW(resolveOutputFile(path("missing/plan.json"), "--output"), OutputTargetError);
    // A file in the way of a folder in the path.
    std::ofstream(path("file")) << "x";
    EXPECT_THROW(resolveOutputFile(path("file/plan.json"), "--output"), OutputTargetError);
    // Standard streams are written in place, as given.
    EXPECT_EQ(resolveOutputFile("/dev/stdout", "--output").mode, OutputMode::InPlace);
    EXPECT_EQ(resolveOutputFile("/dev/stdout", "--output").path, "/dev/stdout");
}

TEST_F(IoLimits, OutputsMayNotBeInputsOrEachOther)
{
    std::ofstream(path("in.yaml")) << "x";
    fs::create_hard_link(path("in.yaml"), path("hard.yaml"));
    fs::create_symlink("in.yaml", path("soft.yaml"));
    for (const char *alias : {"in.yaml", "hard.yaml", "soft.yaml", "./in.yaml"})
        EXPECT_THROW(checkOutputTargets({{"--output", path(alias), OutputKind::File}}, {path("in.yaml")}),
                     OutputTargetError)
            << alias;
    // Two outputs that do not exist yet, spelt differently.
    EXPECT_THROW(checkOutputTargets({{"--output", path("k.json"), OutputKind::File},
                                     {"--svg", (dir_ / "." / "k.json").string(), OutputKind::File}},
                                    {}),
                 OutputTargetError);
    // Devices may repeat; distinct files are fine.
    EXPECT_NO_THROW(checkOutputTargets(
        {{"--output", "/dev/null", OutputKind::File}, {"--svg", "/dev/null", OutputKind::File}}, {path("in.yaml")}));
    EXPECT_NO_THROW(
        checkOutputTargets({{"--output", path("a.json"), OutputKind::File}, {"--svg", path("a.svg"), OutputKind::File}},
                           {path("in.yaml")}));
    EXPECT_TRUE(files().size() == 3u);  // checking creates nothing
}

TEST_F(IoLimits, FolderOutputsAreCheckedAsFolders)
{
    std::ofstream(path("file")) << "x";
    EXPECT_NO_THROW(checkOutputTargets({{"--out", dir_.string(), OutputKind::Folder}}, {}));
    EXPECT_NO_THROW(checkOutputTargets({{"--out", path("new") + "/", OutputKind::Folder}}, {}));
    EXPECT_THROW(checkOutputTargets({{"--out", path("file"), OutputKind::Folder}}, {}), OutputTargetError);
    EXPECT_THROW(checkOutputTargets({{"--out", path("missing/new"), OutputKind::Folder}}, {}), OutputTargetError);
    EXPECT_THROW(checkOutputTargets({{"--out", "", OutputKind::Folder}}, {}), OutputTargetError);
}

TEST_F(IoLimits, ASignalDuringAWriteLeavesNoTemporary)
{
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
        removeTemporariesOnSignals();
        AtomicFileWriter writer(path("plan.json"));
        writer.stream() << "half a plan" << std::flush;
        ::raise(SIGTERM);
        ::_exit(0);  // not reached: SIGTERM's default action ends the process
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
    EXPECT_TRUE(files().empty());
}

namespace
{
    void exitSeven(int)
    {
        ::_exit(7);
    }
}  // namespace

TEST_F(IoLimits, TheCleanupPassesTheSignalOnToTheHandlerBeforeIt)
{
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
        ::signal(SIGINT, exitSeven);
        removeTemporariesOnSignals();
        AtomicFileWriter writer(path("plan.json"));
        writer.stream() << "half a plan" << std::flush;
        ::raise(SIGINT);
        ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 7) << status;
    EXPECT_TRUE(files().empty());
}

TEST_F(IoLimits, InputsThatAreNotRegularFilesAreRefusedBeforeReading)
{
    ASSERT_EQ(::mkfifo(path("in.fifo").c_str(), 0644), 0);
    fs::create_symlink("/dev/zero", path("zero"));
    for (const char *name : {"in.fifo", "zero", "."})
        EXPECT_THROW(readInputFile(path(name), "a scenario file"), InputError) << name;
    EXPECT_THROW(readInputFile(path("missing.yaml"), "a scenario file"), InputError);
    EXPECT_THROW(readInputFile("", "a scenario file"), InputError);
}

TEST_F(IoLimits, InputsAboveTheSizeLimitAreRefused)
{
    {
        std::ofstream out(path("at.yaml"));
        out << std::string(limits::kMaxInputFileBytes, '#');
    }
    EXPECT_EQ(readInputFile(path("at.yaml"), "a file").size(), limits::kMaxInputFileBytes);
    std::ofstream(path("at.yaml"), std::ios::app) << "#";
    try
    {
        readInputFile(path("at.yaml"), "a scenario file");
        FAIL() << "a file over the limit was read";
    }
    catch (const InputError &error)
    {
        EXPECT_EQ(error.problem(), "too large for a scenario file: the limit is 524288 bytes");
    }
}
