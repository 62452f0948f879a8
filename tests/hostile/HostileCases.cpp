#include "HostileCases.h"

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <sstream>

namespace ompl_pushr::hostile
{
    namespace
    {
        // ---------------------------------------------------------------- files a case starts from

        void writeText(const fs::path &path, const std::string &text)
        {
            std::ofstream(path, std::ios::binary) << text;
        }

        std::string readText(const fs::path &path)
        {
            std::ifstream in(path, std::ios::binary);
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }

        /** A small valid format B scenario: two cars, two blocks, in a 4 x 6 m workspace. */
        const std::string kSmallScenario = R"(num_agent: 2
num_task: 2
num_waypoint: 2
scale: 2
minx: 0
miny: 0
maxx: 4
maxy: 6
car1: [1, 0.5, 1.5708]
car2: [3, 0.5, 1.5708]
task1: [[1, 2.5, 1.5708], [1, 4.5, 1.5708]]
task2: [[3, 2.5, 1.5708], [3, 4.5, 1.5708]]
)";

        std::string replaced(std::string text, const std::string &from, const std::string &to)
        {
            const std::size_t at = text.find(from);
            if (at != std::string::npos)
                text.replace(at, from.size(), to);
            return text;
        }

        /** A format B scenario with robots in rows of 40 (1.75 m apart) and blocks in rows above them. */
        std::string manyRobotsScenario(std::size_t robots, std::size_t blocks, double side, double scale)
        {
            std::ostringstream out;
            out << "num_agent: " << robots << "\nnum_task: " << blocks << "\nnum_waypoint: 2\nscale: " << scale
                << "\nminx: 0\nminy: 0\nmaxx: " << side << "\nmaxy: " << side << "\n";
            for (std::size_t i = 0; i < robots; ++i)
                out << "car" << i + 1 << ": [" << (i % 40) * 1.75 + 1 << "," << (i / 40) * 1.0 + 0.5 << ",1.5708]\n";
            for (std::size_t j = 0; j < blocks; ++j)
                out << "task" << j + 1 << ": [[" << (j % 40) * 1.75 + 1 << ", " << (j / 40) * 1.0 + 0.4 * side
                    << ", 1.5708], [" << (j % 40) * 1.75 + 1 << ", " << (j / 40) * 1.0 + 0.6 * side << ", 1.5708]]\n";
            return out.str();
        }

        /** A CL-CBS benchmark instance: agents on a grid 6 m apart driving up the map. */
        std::string clcbsInstance(std::size_t agents, double width, double height)
        {
            std::ostringstream out;
            out << "map:\n  dimensions: [" << width << ", " << height << "]\n  obstacles:\n    - [" << width / 2 << ", "
                << height / 2 << "]\nagents:\n";
            const auto columns = static_cast<std::size_t>(width / 6.0);
            for (std::size_t i = 0; i < agents; ++i)
            {
                const double x = 3.0 + static_cast<double>(i % columns) * 6.0;
                const double y = 3.0 + static_cast<double>(i / columns) * 6.0;
                out << "- {name: a" << i << ", start: [" << x << "," << y << ",0], goal: [" << x << "," << height - y
                    << ",0]}\n";
            }
            return out.str();
        }

        /** An ECBS-TA instance: one goal per agent, starts and goals spread over the map. */
        std::string ecbsTaInstance(std::size_t agents, int width, int height)
        {
            std::ostringstream out;
            out << "map:\n  dimensions: [" << width << ", " << height << "]\n  obstacles: []\nagents:\n";
            const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
            for (std::size_t i = 0; i < agents; ++i)
            {
                const std::size_t start = (i * 2) % cells;
                const std::size_t goal = (i * 2 + 1) % cells;
                out << "  - {name: agent" << i << ", start: [" << start % width << ", " << start / width << "], goal: ["
                    << goal % width << ", " << goal / width << "]}\n";
            }
            return out.str();
        }

        const std::string kSmallEcbsTa =
            "map:\n  dimensions: [8, 8]\n  obstacles: []\nagents:\n"
            "  - {name: agent0, start: [0, 0], potentialGoals: [[7, 7], [0, 7]]}\n"
            "  - {name: agent1, start: [7, 0], potentialGoals: [[7, 7], [0, 7]]}\n";

        /** The bundled CL-CBS instance format with 5 agents on an empty 50 x 50 map. */
        std::string smallClcbs()
        {
            return clcbsInstance(5, 50, 50);
        }

        // ---------------------------------------------------------------- what a case leaves behind

        bool isSymlink(const fs::path &path)
        {
            std::error_code error;
            return fs::is_symlink(fs::symlink_status(path, error));
        }

        bool isCharacterDevice(const fs::path &path)
        {
            struct stat status
            {
            };
            return ::lstat(path.c_str(), &status) == 0 && S_ISCHR(status.st_mode);
        }

        bool isFifo(const fs::path &path)
        {
            struct stat status
            {
            };
            return ::lstat(path.c_str(), &status) == 0 && S_ISFIFO(status.st_mode);
        }

        /** "" if \e path still holds \e content, else what happened to it. */
        std::string unchanged(const fs::path &path, const std::string &content)
        {
            if (!fs::exists(path))
                return path.filename().string() + " was removed";
            return readText(path) == content ? "" : path.filename().string() + " was overwritten";
        }

        std::string absent(const fs::path &path)
        {
            return fs::exists(fs::symlink_status(path)) ? path.filename().string() + " should not exist" : "";
        }

        std::string planWritten(const fs::path &path)
        {
            const std::string text = readText(path);
            return text.find("ompl_pushr.plan") != std::string::npos ? "" : path.filename().string() + " holds no plan";
        }

        /** /dev/null and /dev/zero must stay character devices whatever a case does. */
        std::string systemDevicesIntact()
        {
            if (!isCharacterDevice("/dev/null"))
                return "/dev/null is no longer a character device";
            if (!isCharacterDevice("/dev/zero"))
                return "/dev/zero is no longer a character device";
            return "";
        }

        std::string first(std::initializer_list<std::string> problems)
        {
            for (const std::string &problem : problems)
                if (!problem.empty())
                    return problem;
            return "";
        }

        // ---------------------------------------------------------------- building the catalogue

        using Prepare = std::function<bool(const fs::path &)>;
        using Check = std::function<std::string(const fs::path &, const ChildRun &)>;

        /** Prepares a folder holding one file. */
        Prepare withFile(const std::string &name, std::function<std::string()> content)
        {
            return [name, content](const fs::path &dir)
            {
                writeText(dir / name, content());
                return true;
            };
        }

        Prepare withScenario(const std::string &text)
        {
            return withFile("in.yaml", [text] { return text; });
        }

        Prepare both(Prepare a, Prepare b)
        {
            return [a, b](const fs::path &dir) { return a(dir) && b(dir); };
        }

        Check nothing()
        {
            return [](const fs::path &, const ChildRun &) { return std::string(); };
        }

        Check inputUnchanged(const std::string &name, const std::string &content)
        {
            return [name, content](const fs::path &dir, const ChildRun &) { return unchanged(dir / name, content); };
        }

        class Catalogue
        {
        public:
            void add(HostileCase hostileCase)
            {
                if (!hostileCase.prepare)
                    hostileCase.prepare = [](const fs::path &) { return true; };
                if (!hostileCase.check)
                    hostileCase.check = nothing();
                cases_.push_back(std::move(hostileCase));
            }

            /** A usage error (exit 2) of a command line that needs no files of its own. */
            void usage(const std::string &name, std::vector<std::string> arguments, const std::string &message)
            {
                add({name, std::move(arguments), {2}, message, 0.0, nullptr, nullptr, {}});
            }

            std::vector<HostileCase> cases_;
        };

        void addOutputCases(Catalogue &catalogue)
        {
            const std::string plan = "{data}/ex1.yaml";
            catalogue.add({"PlanOutputIsTheInput",
                           {"plan", "{dir}/in.yaml", "-o", "{dir}/in.yaml"},
                           {2},
                           "an output never replaces an input",
                           0.0,
                           withScenario(kSmallScenario),
                           inputUnchanged("in.yaml", kSmallScenario)});
            catalogue.add({"PlanOutputIsTheInputThroughALink",
                           {"plan", "{dir}/in.yaml", "-o", "{dir}/link.yaml"},
                           {2},
                           "an output never replaces an input",
                           0.0,
                           both(withScenario(kSmallScenario),
                                [](const fs::path &dir)
                                {
                                    fs::create_symlink("in.yaml", dir / "link.yaml");
                                    return true;
                                }),
                           [](const fs::path &dir, const ChildRun &)
                           {
                               return first({unchanged(dir / "in.yaml", kSmallScenario),
                                             isSymlink(dir / "link.yaml") ? "" : "the link was replaced"});
                           }});
            catalogue.add({"PlanOutputIsAHardLinkOfTheInput",
                           {"plan", "{dir}/in.yaml", "-o", "{dir}/hard.yaml"},
                           {2},
                           "an output never replaces an input",
                           0.0,
                           both(withScenario(kSmallScenario),
                                [](const fs::path &dir)
                                {
                                    fs::create_hard_link(dir / "in.yaml", dir / "hard.yaml");
                                    return true;
                                }),
                           inputUnchanged("in.yaml", kSmallScenario)});
            catalogue.add({"PlanSvgIsTheOutput",
                           {"plan", plan, "-o", "{dir}/k.json", "--svg", "{dir}/./k.json"},
                           {2},
                           "is the same file as --output",
                           0.0,
                           nullptr,
                           [](const fs::path &dir, const ChildRun &) { return absent(dir / "k.json"); }});
            catalogue.add({"SimulateSvgIsTheInput",
                           {"simulate", "{dir}/in.yaml", "--trials", "1", "--svg", "{dir}/in.yaml"},
                           {2},
                           "an output never replaces an input",
                           0.0,
                           withScenario(kSmallScenario),
                           inputUnchanged("in.yaml", kSmallScenario)});
            catalogue.add({"ClcbsOutputIsTheInput",
                           {"clcbs", "{dir}/in.yaml", "-o", "{dir}/in.yaml"},
                           {2},
                           "an output never replaces an input",
                           0.0,
                           withFile("in.yaml", smallClcbs),
                           inputUnchanged("in.yaml", smallClcbs())});
            catalogue.add({"AssignOutputIsTheInput",
                           {"assign", "{dir}/in.yaml", "-o", "{dir}/in.yaml"},
                           {2},
                           "an output never replaces an input",
                           0.0,
                           withFile("in.yaml", [] { return kSmallEcbsTa; }),
                           inputUnchanged("in.yaml", kSmallEcbsTa)});
            catalogue.usage("PlanOutputIsEmpty", {"plan", plan, "-o", ""}, "--output '': the path is empty");
            catalogue.add({"PlanOutputIsAFolder",
                           {"plan", plan, "-o", "{dir}"},
                           {2},
                           "is a folder; give a file name",
                           0.0,
                           nullptr,
                           nullptr});
            catalogue.add({"PlanOutputInAMissingFolder",
                           {"plan", plan, "-o", "{dir}/no/such/plan.json"},
                           {2},
                           "does not exist",
                           0.0,
                           nullptr,
                           nullptr});
            catalogue.add(
                {"PlanOutputIsReadOnly",
                 {"plan", plan, "-o", "{dir}/ro.json"},
                 {2},
                 "is read-only",
                 0.0,
                 [](const fs::path &dir)
                 {
                     writeText(dir / "ro.json", "keep");
                     fs::permissions(dir / "ro.json",
                                     fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
                     return true;
                 },
                 [](const fs::path &dir, const ChildRun &)
                 {
                     const bool readOnly =
                         (fs::status(dir / "ro.json").permissions() & fs::perms::owner_write) == fs::perms::none;
                     return first({unchanged(dir / "ro.json", "keep"), readOnly ? "" : "ro.json became writable"});
                 }});
            catalogue.add({"PlanOutputIsAFifo",
                           {"plan", plan, "-o", "{dir}/pipe"},
                           {2},
                           "is a FIFO (named pipe)",
                           0.0,
                           [](const fs::path &dir) { return ::mkfifo((dir / "pipe").c_str(), 0644) == 0; },
                           [](const fs::path &dir, const ChildRun &)
                           { return isFifo(dir / "pipe") ? "" : "the FIFO was replaced"; }});
            catalogue.add({"PlanOutputThroughASymlinkReplacesItsTarget",
                           {"plan", plan, "-o", "{dir}/link.json"},
                           {0},
                           "",
                           0.0,
                           [](const fs::path &dir)
                           {
                               writeText(dir / "target.json", "old");
                               fs::create_symlink("target.json", dir / "link.json");
                               return true;
                           },
                           [](const fs::path &dir, const ChildRun &)
                           {
                               return first({isSymlink(dir / "link.json") ? "" : "the link was replaced by a file",
                                             planWritten(dir / "target.json")});
                           }});
            catalogue.add({"PlanOutputThroughADanglingSymlinkCreatesItsTarget",
                           {"plan", plan, "-o", "{dir}/link.json"},
                           {0},
                           "",
                           0.0,
                           [](const fs::path &dir)
                           {
                               fs::create_symlink("new.json", dir / "link.json");
                               return true;
                           },
                           [](const fs::path &dir, const ChildRun &)
                           {
                               return first({isSymlink(dir / "link.json") ? "" : "the link was replaced by a file",
                                             planWritten(dir / "new.json")});
                           }});
            catalogue.add({"PlanOutputIsALinkToDevNull",
                           {"plan", plan, "-o", "{dir}/null", "--svg", "{dir}/null"},
                           {0},
                           "",
                           0.0,
                           [](const fs::path &dir)
                           {
                               fs::create_symlink("/dev/null", dir / "null");
                               return true;
                           },
                           [](const fs::path &dir, const ChildRun &) {
                               return first({isSymlink(dir / "null") ? "" : "the link to /dev/null was replaced",
                                             systemDevicesIntact()});
                           }});
            catalogue.add(
                {"PlanOutputIsACharacterDevice",
                 {"plan", plan, "-o", "{dir}/null"},
                 {0},
                 "",
                 0.0,
                 [](const fs::path &dir)  // root only: a private copy of /dev/null
                 { return ::geteuid() == 0 && ::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0; },
                 [](const fs::path &dir, const ChildRun &)
                 { return isCharacterDevice(dir / "null") ? "" : "the device was replaced"; }});
            catalogue.add({"PlanOutputIsStandardOutput",
                           {"plan", plan, "-o", "/dev/stdout"},
                           {0},
                           "stdout:ompl_pushr.plan",
                           0.0,
                           nullptr,
                           [](const fs::path &, const ChildRun &) { return systemDevicesIntact(); }});
        }

        void addInputCases(Catalogue &catalogue)
        {
            catalogue.add({"ValidateDevZero",
                           {"validate", "{dir}/zero"},
                           {1},
                           "is a character device, not a scenario file",
                           0.0,
                           [](const fs::path &dir)
                           {
                               fs::create_symlink("/dev/zero", dir / "zero");
                               return true;
                           },
                           [](const fs::path &, const ChildRun &) { return systemDevicesIntact(); }});
            catalogue.add({"ValidateFifo",
                           {"validate", "{dir}/in.fifo"},
                           {1},
                           "is a FIFO (named pipe), not a scenario file",
                           0.0,
                           [](const fs::path &dir) { return ::mkfifo((dir / "in.fifo").c_str(), 0644) == 0; },
                           nullptr});
            catalogue.add({"ValidateFolder", {"validate", "{dir}"}, {1}, "is a folder", 0.0, nullptr, nullptr});
            catalogue.add({"ValidateMissingFile",
                           {"validate", "{dir}/missing.yaml"},
                           {1},
                           "no such file",
                           0.0,
                           nullptr,
                           nullptr});
            // 50 MB, but sparse: refused by its size before a byte is read.
            for (const auto &[command, name] :
                 {std::pair<std::string, std::string>{"validate", "ValidateFiftyMegabyteFile"},
                  {"plan", "PlanFiftyMegabyteFile"},
                  {"clcbs", "ClcbsFiftyMegabyteFile"},
                  {"assign", "AssignFiftyMegabyteFile"}})
            {
                std::vector<std::string> arguments{command, "{dir}/big.yaml"};
                if (command == "plan")
                    arguments.insert(arguments.end(), {"-o", "{dir}/plan.json"});
                catalogue.add({name,
                               arguments,
                               {1},
                               "the limit is 524288 bytes",
                               0.0,
                               [](const fs::path &dir)
                               {
                                   std::ofstream(dir / "big.yaml");
                                   fs::resize_file(dir / "big.yaml", 50u << 20);
                                   return true;
                               },
                               nullptr});
            }
            catalogue.add(
                {"ValidateJustOverTheSizeLimit",
                 {"validate", "{dir}/big.yaml"},
                 {1},
                 "the limit is 524288 bytes",
                 0.0,
                 withFile("big.yaml", [] { return kSmallScenario + "# " + std::string(1u << 19, 'x') + "\n"; }),
                 nullptr});
            // Just under the cap, and the worst kind for yaml-cpp's memory: one long flow sequence.
            catalogue.add({"ValidateHalfAMegabyteOfNumbers",
                           {"validate", "{dir}/numbers.yaml"},
                           {0},
                           "stdout:valid: 2 robots, 2 blocks",
                           0.0,
                           withFile("numbers.yaml",
                                    []
                                    {
                                        std::string text = kSmallScenario + "pad: [";
                                        while (text.size() < (1u << 19) - 16)
                                            text += "1.5, ";
                                        return text + "0]\n";
                                    }),
                           nullptr});
        }

        void addNumberCases(Catalogue &catalogue)
        {
            const std::string ex1 = "{data}/ex1.yaml";
            const auto simulate = [&](std::vector<std::string> options)
            {
                std::vector<std::string> arguments{"simulate", ex1};
                arguments.insert(arguments.end(), options.begin(), options.end());
                return arguments;
            };
            catalogue.usage("SimulateNegativeTrials", simulate({"--trials", "-1"}),
                            "--trials -1: must be a whole number from 1 to 1000000");
            catalogue.usage("SimulateZeroTrials", simulate({"--trials", "0"}), "--trials 0: must be a whole number");
            catalogue.usage("SimulateTenMillionTrials", simulate({"--trials", "10000000"}),
                            "--trials 10000000: must be a whole number from 1 to 1000000");
            catalogue.usage("SimulateFractionalTrials", simulate({"--trials", "1.5"}), "--trials 1.5: must be");
            catalogue.usage("SimulateWordTrials", simulate({"--trials", "many"}), "--trials many: must be");
            catalogue.usage("SimulateHugeTrials", simulate({"--trials", "99999999999999999999999"}),
                            "must be a whole number from 1 to 1000000");
            catalogue.usage("SimulateNegativeJobs", simulate({"--jobs", "-1"}),
                            "--jobs -1: must be a whole number from 1 to 1024");
            catalogue.usage("SimulateZeroJobs", simulate({"--jobs", "0"}), "--jobs 0: must be");
            catalogue.usage("SimulateTooManyJobs", simulate({"--jobs", "5000"}), "--jobs 5000: must be");
            catalogue.usage("SimulateNegativeSeed", simulate({"--seed", "-1"}),
                            "--seed -1: must be a whole number >= 0");
            catalogue.usage("SimulateNanPerturbation", simulate({"--perturb", "nan"}),
                            "--perturb nan: must be a finite number from 0 to 1");
            catalogue.usage("SimulateNegativePerturbation", simulate({"--perturb", "-0.1"}), "--perturb -0.1: must be");
            catalogue.usage("SimulateInfinitePerturbation", simulate({"--perturb", "inf"}), "--perturb inf: must be");
            catalogue.usage("SimulateZeroSpeedGain", simulate({"--speed-gain", "0"}), "--speed-gain 0: must be");
            catalogue.usage("SimulateInfiniteSteeringOffset", simulate({"--steering-offset", "inf"}),
                            "--steering-offset inf: must be");
            catalogue.usage("SimulateNegativeCommandDelay", simulate({"--command-delay", "-1"}),
                            "--command-delay -1: must be a whole number from 0 to 100");
            catalogue.usage("SimulateNanTimeLimit", simulate({"--time-limit", "nan"}), "--time-limit nan: must be");
            catalogue.usage("PlanNegativeTimeLimit", {"plan", ex1, "-o", "{dir}/p.json", "--time-limit", "-1"},
                            "--time-limit -1: must be a number > 0");
            catalogue.usage("PlanZeroTimeLimit", {"plan", ex1, "-o", "{dir}/p.json", "--time-limit", "0"},
                            "--time-limit 0: must be");
            catalogue.usage("PlanUnknownAssignment", {"plan", ex1, "-o", "{dir}/p.json", "--assignment", "best"},
                            "--assignment best: must be ta or given");
            catalogue.usage("ClcbsNegativeBatch", {"clcbs", "{dir}/x.yaml", "--batch", "-1"},
                            "--batch -1: must be a whole number from 0 to 1000");
            catalogue.usage("ClcbsUnknownPlanner", {"clcbs", "{dir}/x.yaml", "--planner", "astar"},
                            "--planner astar: must be clcbs, pp, CLCBS, Prioritized,");
            catalogue.usage("ClcbsNanTimeLimit", {"clcbs", "{dir}/x.yaml", "--time-limit", "nan"},
                            "--time-limit nan: must be");
            catalogue.usage("AssignInfiniteW", {"assign", ex1, "--w", "inf"}, "--w inf: must be a finite number >= 1");
            catalogue.usage("AssignNanW", {"assign", ex1, "--w", "nan"}, "--w nan: must be");
            catalogue.usage("AssignWBelowOne", {"assign", ex1, "--w", "0.5"}, "--w 0.5: must be");
            catalogue.usage("AssignNegativeCellSize", {"assign", ex1, "--cell-size", "-1"}, "--cell-size -1: must be");
            catalogue.usage("AssignTinyCellSize", {"assign", ex1, "--cell-size", "1e-9"},
                            "--cell-size 1e-09: makes a grid of");
            catalogue.usage("RunUnknownOption", {"run", "--frobnicate"}, "unrecognised option '--frobnicate'");
            catalogue.add({"SimulateJobsAboveTheCoresAreLowered",
                           simulate({"--trials", "2", "--jobs", "200"}),
                           {0},
                           "hardware threads; using",
                           0.0,
                           nullptr,
                           nullptr});
            ChildOptions noThreads;
            noThreads.stackLimitBytes = std::uintmax_t(1) << 42;  // every thread stack would be 4 TB
            catalogue.add({"SimulateWhenNoThreadCanStart",
                           simulate({"--trials", "2", "--jobs", "2"}),
                           {0},
                           "cannot start worker threads",
                           0.0,
                           nullptr,
                           nullptr,
                           noThreads});
        }

        void addLimitCases(Catalogue &catalogue)
        {
            const std::string ex3 = "{data}/ex3.yaml";
            catalogue.add({"AssignHugeWEndsByItsLimit",
                           {"assign", ex3, "--w", "1e9", "--time-limit", "2"},
                           {0, 3},
                           "",
                           2.0,
                           nullptr,
                           nullptr});
            catalogue.add({"PlanTimeLimitOf1e10MeansNoLimit",
                           {"plan", ex3, "-o", "{dir}/p.json", "--time-limit", "1e10"},
                           {0},
                           "",
                           0.0,
                           nullptr,
                           [](const fs::path &dir, const ChildRun &) { return planWritten(dir / "p.json"); }});
            catalogue.add({"AssignInfiniteTimeLimitMeansNoLimit",
                           {"assign", ex3, "--time-limit", "inf"},
                           {0},
                           "",
                           0.0,
                           nullptr,
                           nullptr});
            // 10,000 agents take more than the file size limit; 2,000 fit in it and meet the agent cap.
            catalogue.add({"ClcbsTenThousandAgents",
                           {"clcbs", "{dir}/in.yaml", "--time-limit", "1"},
                           {1},
                           "the limit is 524288 bytes",
                           1.0,
                           withFile("in.yaml", [] { return clcbsInstance(10000, 600, 3000); }),
                           nullptr});
            catalogue.add({"ClcbsTwoThousandAgents",
                           {"clcbs", "{dir}/in.yaml", "--time-limit", "1"},
                           {1},
                           "more than the limit of 1000 agents",
                           1.0,
                           withFile("in.yaml", [] { return clcbsInstance(2000, 600, 600); }),
                           nullptr});
            catalogue.add({"ClcbsThousandAgentsEndByTheLimit",
                           {"clcbs", "{dir}/in.yaml", "--time-limit", "1"},
                           {0, 3},
                           "",
                           1.0,
                           withFile("in.yaml", [] { return clcbsInstance(1000, 300, 600); }),
                           nullptr});
            catalogue.add({"ClcbsMapBeyondTheCoordinateLimit",
                           {"clcbs", "{dir}/in.yaml"},
                           {1},
                           "is beyond the coordinate limit",
                           0.0,
                           withFile("in.yaml", [] { return replaced(smallClcbs(), "[50, 50]", "[1e6, 50]"); }),
                           nullptr});
            catalogue.add({"AssignTenThousandAgents",
                           {"assign", "{dir}/in.yaml", "--time-limit", "1"},
                           {1},
                           "the limit is 524288 bytes",
                           1.0,
                           withFile("in.yaml", [] { return ecbsTaInstance(10000, 200, 200); }),
                           nullptr});
            catalogue.add({"AssignTwoThousandAgents",
                           {"assign", "{dir}/in.yaml", "--time-limit", "1"},
                           {1},
                           "more than the limit of 1000 agents",
                           1.0,
                           withFile("in.yaml", [] { return ecbsTaInstance(2000, 200, 200); }),
                           nullptr});
            catalogue.add({"AssignThousandAgentsEndByTheLimit",
                           {"assign", "{dir}/in.yaml", "--time-limit", "1"},
                           {0, 3},
                           "",
                           1.0,
                           withFile("in.yaml", [] { return ecbsTaInstance(1000, 64, 64); }),
                           nullptr});
            catalogue.add({"AssignMapOfSixteenMillionCells",
                           {"assign", "{dir}/in.yaml"},
                           {1},
                           "cells, more than the limit of 2097152",
                           0.0,
                           withFile("in.yaml", [] { return ecbsTaInstance(2, 4096, 4096); }),
                           nullptr});
            catalogue.add({"PlanTenThousandRobots",
                           {"plan", "{dir}/in.yaml", "-o", "{dir}/p.json", "--time-limit", "2"},
                           {1},
                           "num_agent: is more than the limit of 1000 robots",
                           2.0,
                           withScenario(manyRobotsScenario(10000, 10, 300, 2)),
                           nullptr});
            catalogue.add({"AssignThousandRobotsThousandBlocks",
                           {"assign", "{dir}/in.yaml", "--time-limit", "2"},
                           {1},
                           "robot-block pairs for the task assignment, more than the limit of 40000",
                           2.0,
                           withScenario(manyRobotsScenario(1000, 1000, 70, 2)),
                           nullptr});
            catalogue.add({"PlanThousandRobotsEndsByItsLimit",
                           {"plan", "{dir}/in.yaml", "-o", "{dir}/p.json", "--time-limit", "2"},
                           {0, 3},
                           "",
                           2.0,
                           withScenario(manyRobotsScenario(1000, 40, 70, 2)),
                           nullptr});
            catalogue.add({"PlanTwoHundredRobotsAndBlocksEndsByItsLimit",
                           {"plan", "{dir}/in.yaml", "-o", "{dir}/p.json", "--time-limit", "1"},
                           {0, 3},
                           "",
                           1.0,
                           withScenario(manyRobotsScenario(200, 200, 70, 2)),
                           nullptr});
            catalogue.add({"PlanNarrowTenKilometreMap",
                           {"plan", "{dir}/in.yaml", "-o", "{dir}/p.json", "--time-limit", "2"},
                           {0, 3},
                           "",
                           2.0,
                           withScenario("num_agent: 1\nnum_task: 1\nscale: 2\nminx: 0\nminy: 0\nmaxx: 1.5\n"
                                        "maxy: 10000\ncar1: [0.75, 1, 1.5708]\n"
                                        "task1: [[0.75, 5000, 1.5708], [0.75, 9000, 1.5708]]\n"),
                           nullptr});
            catalogue.add({"SimulateWithManyTrialsIsInterrupted",
                           {"simulate", "{data}/ex1.yaml", "--trials", "100000", "--svg", "{dir}/run.svg"},
                           {128 + SIGINT},
                           "",
                           0.0,
                           nullptr,
                           [](const fs::path &dir, const ChildRun &) { return absent(dir / "run.svg"); },
                           ChildOptions{60.0, 1.0, SIGINT, 0}});
            // The study aggregates as it goes: a million trials start as small as one.
            catalogue.add({"SimulateMillionTrialsStartsSmall",
                           {"simulate", "{data}/ex1.yaml", "--trials", "1000000", "--jobs", "2"},
                           {128 + SIGTERM},
                           "",
                           0.0,
                           nullptr,
                           nullptr,
                           ChildOptions{60.0, 2.0, SIGTERM, 0}});
        }

        void addScenarioCases(Catalogue &catalogue)
        {
            const auto scenarioCase = [&](const std::string &name, const std::string &text, const std::string &message)
            {
                catalogue.add(
                    {"Validate" + name, {"validate", "{dir}/in.yaml"}, {1}, message, 0.0, withScenario(text), nullptr});
                catalogue.add({"Plan" + name,
                               {"plan", "{dir}/in.yaml", "-o", "{dir}/p.json"},
                               {1},
                               message,
                               0.0,
                               withScenario(text),
                               [](const fs::path &dir, const ChildRun &) { return absent(dir / "p.json"); }});
            };
            scenarioCase("HugeBounds", replaced(kSmallScenario, "maxx: 4", "maxx: 1e308"),
                         "maxx: lies beyond the coordinate limit");
            scenarioCase("NegativeHugeBounds", replaced(kSmallScenario, "minx: 0", "minx: -1e308"),
                         "minx: lies beyond the coordinate limit");
            scenarioCase("ScaleOfAMillion", replaced(kSmallScenario, "scale: 2", "scale: 1e6"),
                         "scale: must lie in [0.1, 100]");
            scenarioCase("TinyScale", replaced(kSmallScenario, "scale: 2", "scale: 1e-9"),
                         "scale: must lie in [0.1, 100]");
            scenarioCase("GridBeyondTheCellLimit",
                         replaced(replaced(kSmallScenario, "maxx: 4", "maxx: 50000"), "maxy: 6", "maxy: 50000"),
                         "more than the limit of 2097152");
            scenarioCase("CarsOverlapping",
                         replaced(kSmallScenario, "car2: [3, 0.5, 1.5708]", "car2: [1.2, 0.5, 1.5708]"),
                         "car2: the car's footprint at its start overlaps car1's");
            scenarioCase("CarOnABlock", replaced(kSmallScenario, "car2: [3, 0.5, 1.5708]", "car2: [3, 2.3, 1.5708]"),
                         "car2: the car starts on the block of task2[0]");
            scenarioCase("CarInAnObstacle", kSmallScenario + "obstacles: [{box: [3, 0.8, 0, 0.4, 0.2]}]\n",
                         "car2: the car's footprint at its start overlaps obstacles[0]");

            const std::string onGoal = replaced(kSmallScenario, "task1: [[1, 2.5, 1.5708], [1, 4.5, 1.5708]]",
                                                "task1: [[1, 3, 1.5708], [1, 3, 1.5708]]");
            catalogue.add({"ValidateBlockOnItsGoal",
                           {"validate", "{dir}/in.yaml"},
                           {0},
                           "stdout:the block starts on its goal",
                           0.0,
                           withScenario(onGoal),
                           nullptr});
            catalogue.add({"PlanBlockOnItsGoal",
                           {"plan", "{dir}/in.yaml", "-o", "{dir}/p.json"},
                           {0},
                           "stdout:already on its goal: task1",
                           0.0,
                           withScenario(onGoal),
                           [](const fs::path &dir, const ChildRun &) { return planWritten(dir / "p.json"); }});
            catalogue.add({"SimulateBlockOnItsGoal",
                           {"simulate", "{dir}/in.yaml", "--trials", "2"},
                           {0},
                           "stdout:success rate   1.00",
                           0.0,
                           withScenario(onGoal),
                           nullptr});
            const std::string allOnGoal = replaced(onGoal, "task2: [[3, 2.5, 1.5708], [3, 4.5, 1.5708]]",
                                                   "task2: [[3, 4.5, 1.5708], [3, 4.5, 1.5708]]");
            catalogue.add({"RunEveryBlockOnItsGoal",
                           {"run", "{dir}/in.yaml"},
                           {0},
                           "stdout:already on its goal: task1, task2",
                           0.0,
                           withScenario(allOnGoal),
                           nullptr});
            catalogue.add({"DefaultRun", {}, {0}, "stdout:SUCCESS", 0.0, nullptr, nullptr});
        }

        std::vector<HostileCase> makeCatalogue()
        {
            Catalogue catalogue;
            addOutputCases(catalogue);
            addInputCases(catalogue);
            addNumberCases(catalogue);
            addLimitCases(catalogue);
            addScenarioCases(catalogue);
            return std::move(catalogue.cases_);
        }
    }  // namespace

    const std::vector<HostileCase> &hostileCases()
    {
        static const std::vector<HostileCase> cases = makeCatalogue();
        return cases;
    }

    std::vector<std::string> expandedArguments(const HostileCase &hostileCase, const fs::path &dir,
                                               const CaseEnvironment &environment)
    {
        std::vector<std::string> arguments;
        for (std::string argument : hostileCase.arguments)
        {
            for (const auto &[from, to] : {std::pair<std::string, std::string>{"{dir}", dir.string()},
                                           std::pair<std::string, std::string>{"{data}", environment.scenarios}})
                for (std::size_t at = argument.find(from); at != std::string::npos; at = argument.find(from))
                    argument.replace(at, from.size(), to);
            arguments.push_back(argument);
        }
        return arguments;
    }

    std::string commandLine(const HostileCase &hostileCase)
    {
        std::string line = "pushr";
        for (const std::string &argument : hostileCase.arguments)
            line += " " + (argument.empty() ? std::string("''") : argument);
        return line;
    }

    ChildRun runCase(const HostileCase &hostileCase, const fs::path &dir, const fs::path &captureDirectory,
                     const CaseEnvironment &environment)
    {
        return runChild(environment.pushr, expandedArguments(hostileCase, dir, environment), dir, captureDirectory,
                        hostileCase.child);
    }

    std::vector<std::string> leftoverTemporaries(const fs::path &dir)
    {
        std::vector<std::string> names;
        std::error_code error;
        for (auto it = fs::recursive_directory_iterator(dir, error); !error && it != fs::recursive_directory_iterator();
             it.increment(error))
            if (it->path().filename().string().find(".tmp.") != std::string::npos)
                names.push_back(it->path().filename().string());
        return names;
    }
}  // namespace ompl_pushr::hostile
