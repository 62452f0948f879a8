#include "ompl_pushr/io/OutputTarget.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>

#include "detail/FileKind.h"

namespace ompl_pushr
{
    namespace fs = std::filesystem;

    OutputTargetError::OutputTargetError(const std::string &option, const std::string &path, const std::string &problem)
        : std::runtime_error((option.rfind("--", 0) == 0 || option.empty() ? option : "--" + option) +
                             (path.empty() ? " ''" : " " + path) + ": " + problem)
    {
    }

    namespace
    {
        /** Symbolic links may chain; the kernel gives up after 40 as well. */
        constexpr int kMaxLinkHops = 40;

        /** The descriptor a standard stream path names (/dev/stdout, /dev/fd/3, ...), or -1. */
        int standardStream(const std::string &path)
        {
            static const std::regex streams(R"(/dev/(stdout|stderr)|/dev/fd/([0-9]{1,4})|/proc/self/fd/([0-9]{1,4}))");
            std::smatch match;
            const std::string normal = fs::path(path).lexically_normal().string();
            if (!std::regex_match(normal, match, streams))
                return -1;
            if (match[1].matched)
                return match[1] == "stdout" ? 1 : 2;
            return std::stoi(match[2].matched ? match[2].str() : match[3].str());
        }

        /** The file a path ends up at once its last component is no longer a symbolic link (it may not
            exist: a dangling link names the file to create). */
        fs::path followLinks(const fs::path &path, const std::string &option)
        {
            fs::path current = path;
            for (int hop = 0; hop < kMaxLinkHops; ++hop)
            {
                struct stat status
                {
                };
                if (::lstat(current.c_str(), &status) != 0 || !S_ISLNK(status.st_mode))
                    return current;
                std::error_code error;
                const fs::path target = fs::read_symlink(current, error);
                if (error)
                    throw OutputTargetError(option, path.string(),
                                            "the symbolic link cannot be read: " + error.message());
                current = target.is_absolute() ? target : current.parent_path() / target;
            }
            throw OutputTargetError(option, path.string(), "too many levels of symbolic links");
        }

        std::string folderOf(const fs::path &file)
        {
            const fs::path parent = file.parent_path();
            return parent.empty() ? std::string(".") : parent.string();
        }

        /** Throws unless \e folder exists and the command may create files in it. */
        void requireWritableFolder(const std::string &folder, const std::string &option, const std::string &path)
        {
            struct stat status
            {
            };
            if (::stat(folder.c_str(), &status) != 0 || !S_ISDIR(status.st_mode))
                throw OutputTargetError(option, path, "the folder " + folder + " does not exist");
            if (::access(folder.c_str(), W_OK | X_OK) != 0)
                throw OutputTargetError(option, path, "the folder " + folder + " cannot be written");
        }

        /** Who a path is, for telling whether two paths name one file. */
        struct Identity
        {
            bool exists{false};
            dev_t device{0};
            ino_t inode{0};
            std::string path;  ///< resolved, for files that do not exist yet

            bool operator==(const Identity &other) const
            {
                return exists == other.exists &&
                       (exists ? device == other.device && inode == other.inode : path == other.path);
            }
        };

        Identity identityOf(const std::string &path)
        {
            Identity identity;
            struct stat status
            {
            };
            if (::stat(path.c_str(), &status) == 0)
            {
                identity.exists = true;
                identity.device = status.st_dev;
                identity.inode = status.st_ino;
            }
            std::error_code error;
            identity.path = fs::weakly_canonical(fs::path(path), error).string();
            if (error)
                identity.path = fs::absolute(fs::path(path), error).lexically_normal().string();
            return identity;
        }

        void checkFolderTarget(const OutputTarget &target)
        {
            if (target.path.empty())
                throw OutputTargetError(target.option, target.path, "the path is empty; give a folder");
            fs::path folder = followLinks(target.path, target.option);
            if (!folder.has_filename())  // "out/"
                folder = folder.parent_path();
            struct stat status
            {
            };
            if (::stat(folder.c_str(), &status) == 0)
            {
                if (!S_ISDIR(status.st_mode))
                    throw OutputTargetError(target.option, target.path, "is a file, not a folder");
                if ((status.st_mode & 0222) == 0 || ::access(folder.c_str(), W_OK | X_OK) != 0)
                    throw OutputTargetError(target.option, target.path, "the folder cannot be written");
                return;
            }
            requireWritableFolder(folderOf(folder), target.option, target.path);
        }
    }  // namespace

    ResolvedOutput resolveOutputFile(const std::string &path, const std::string &option)
    {
        if (path.empty())
            throw OutputTargetError(option, path, "the path is empty; give a file name");
        if (const int descriptor = standardStream(path); descriptor >= 0)
            return {path, OutputMode::InPlace, descriptor};
        const fs::path target = followLinks(path, option);
        struct stat status
        {
        };
        if (::stat(target.c_str(), &status) != 0)
        {
            if (errno == ENOTDIR)
                throw OutputTargetError(option, path, "a part of the path is a file, not a folder");
            if (errno != ENOENT)
                throw OutputTargetError(option, path, std::string("cannot be checked: ") + std::strerror(errno));
            requireWritableFolder(folderOf(target), option, path);
            return {target.string(), OutputMode::Replace, -1};
        }
        if (S_ISDIR(status.st_mode))
            throw OutputTargetError(
                option, path, "is a folder; give a file name (such as " + (fs::path(path) / "out.json").string() + ")");
        if (S_ISCHR(status.st_mode))
            return {target.string(), OutputMode::InPlace, -1};
        if (!S_ISREG(status.st_mode))
            throw OutputTargetError(option, path,
                                    "is " + detail::fileKind(status.st_mode) +
                                        "; outputs are regular files, character devices such as /dev/null, or "
                                        "/dev/stdout");
        // Root may write anything; a file nobody may write is still not ours to replace.
        if ((status.st_mode & 0222) == 0 || ::access(target.c_str(), W_OK) != 0)
            throw OutputTargetError(option, path, "is read-only; it is not replaced");
        requireWritableFolder(folderOf(target), option, path);
        return {target.string(), OutputMode::Replace, -1};
    }

    void checkOutputTargets(const std::vector<OutputTarget> &outputs, const std::vector<std::string> &inputs)
    {
        std::vector<std::pair<const OutputTarget *, Identity>> written;
        for (const OutputTarget &output : outputs)
        {
            if (output.kind == OutputKind::Folder)
            {
                checkFolderTarget(output);
                continue;
            }
            const ResolvedOutput resolved = resolveOutputFile(output.path, output.option);
            if (resolved.mode == OutputMode::InPlace)
                continue;  // /dev/null twice, or /dev/stdout twice, harms nothing
            const Identity identity = identityOf(resolved.path);
            for (const std::string &input : inputs)
                if (identityOf(input) == identity)
                    throw OutputTargetError(output.option, output.path,
                                            "is the input file " + input + "; an output never replaces an input");
            for (const auto &[other, otherIdentity] : written)
                if (otherIdentity == identity)
                    throw OutputTargetError(
                        output.option, output.path,
                        "is the same file as " + other->option + " " + other->path + "; give each output its own file");
            written.emplace_back(&output, identity);
        }
    }
}  // namespace ompl_pushr
