// Truncated and mutated versions of the real files: the loader returns a Scenario or throws
// InputError, nothing else (no other exception, no crash, no abort), and what it returns is sane.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ScenarioTestSupport.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/ScenarioLoader.h"

using namespace ompl_pushr;

namespace
{
    const char *const kStems[] = {"ex1", "ex2", "ex3", "ex4", "ex5", "ex6", "ex8", "ex9"};

    // Pieces that YAML or our loader treats specially.
    const char *const kTokens[] = {"[",
                                   "]",
                                   "{",
                                   "}",
                                   ":",
                                   ",",
                                   "- ",
                                   "#",
                                   "'",
                                   "\"",
                                   "&a ",
                                   "*a",
                                   "!!str ",
                                   "|\n",
                                   "\t",
                                   "\n",
                                   "  ",
                                   ".nan",
                                   "-.inf",
                                   "1e999",
                                   "-5",
                                   "0",
                                   "3.14159265358979",
                                   "car1:",
                                   "car9: [1, 1, 0]\n",
                                   "task1:",
                                   "num_agent: 9\n",
                                   "num_task: 0\n",
                                   "? [1]\n",
                                   "~",
                                   "\xc3\x28",
                                   "%YAML 1.2\n---\n",
                                   "<<: *a\n"};

    struct Outcome
    {
        int scenarios{0};
        int errors{0};
    };

    std::string readFile(const std::string &path)
    {
        std::ifstream in(path);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    void checkSane(const Scenario &scenario, const std::string &input)
    {
        ASSERT_FALSE(scenario.robots.empty()) << input;
        ASSERT_FALSE(scenario.blocks.empty()) << input;
        auto inside = [&](const Pose2 &pose)
        {
            return std::isfinite(pose.yaw) && pose.yaw >= -M_PI && pose.yaw < M_PI &&
                   pose.x >= scenario.bounds.minX - 1e-9 && pose.x <= scenario.bounds.maxX + 1e-9 &&
                   pose.y >= scenario.bounds.minY - 1e-9 && pose.y <= scenario.bounds.maxY + 1e-9;
        };
        for (const auto &robot : scenario.robots)
            EXPECT_TRUE(inside(robot.start)) << input;
        for (const auto &block : scenario.blocks)
            EXPECT_TRUE(inside(block.start) && inside(block.goal)) << input;
        EXPECT_GT(scenario.scale, 0.0) << input;
    }

    void feed(const std::string &input, Outcome &outcome)
    {
        try
        {
            std::vector<std::string> warnings;
            checkSane(parseScenario(input, "fuzz.yaml", &warnings), input);
            ++outcome.scenarios;
        }
        catch (const InputError &error)
        {
            ++outcome.errors;
            EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << error.what();
        }
        catch (const std::exception &e)
        {
            ADD_FAILURE() << "unexpected " << typeid(e).name() << ": " << e.what() << "\ninput:\n" << input;
        }
    }
}  // namespace

TEST(ScenarioFuzz, EveryTruncationIsAScenarioOrAnInputError)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    Outcome outcome;
    for (const char *stem : kStems)
    {
        const std::string text = readFile(test::scenarioFile(stem));
        ASSERT_FALSE(text.empty());
        for (std::size_t length = 0; length <= text.size(); ++length)
            feed(text.substr(0, length), outcome);
    }
    std::printf("truncations: %d scenarios, %d input errors\n", outcome.scenarios, outcome.errors);
    // Cutting off trailing comments or whitespace keeps a file valid; cutting data does not.
    EXPECT_GT(outcome.scenarios, 8);
    EXPECT_GT(outcome.errors, 2000);
}

TEST(ScenarioFuzz, RandomMutationsAreScenariosOrInputErrors)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937 random(20240611u);  // fixed seed: failures reproduce
    Outcome outcome;
    for (const char *stem : kStems)
    {
        const std::string original = readFile(test::scenarioFile(stem));
        for (int trial = 0; trial < 1500; ++trial)
        {
            std::string text = original;
            const int edits = 1 + static_cast<int>(random() % 3);
            for (int e = 0; e < edits && !text.empty(); ++e)
            {
                const std::size_t at = random() % text.size();
                const std::string token = kTokens[random() % (sizeof kTokens / sizeof *kTokens)];
                switch (random() % 4)
                {
                    case 0:  // overwrite a character
                        text.replace(at, 1, token);
                        break;
                    case 1:  // insert
                        text.insert(at, token);
                        break;
                    case 2:  // delete a short run
                        text.erase(at, 1 + random() % 8);
                        break;
                    default:  // duplicate a chunk elsewhere
                    {
                        const std::string chunk = text.substr(at, 1 + random() % 40);
                        text.insert(random() % text.size(), chunk);
                    }
                }
            }
            feed(text, outcome);
        }
    }
    std::printf("mutations: %d scenarios, %d input errors\n", outcome.scenarios, outcome.errors);
    EXPECT_GT(outcome.scenarios, 100);  // harmless edits (in comments, duplicated spaces) survive
    EXPECT_GT(outcome.errors, 3000);
}

TEST(ScenarioFuzz, PathologicalInputs)
{
    Outcome outcome;
    feed(std::string(100000, '['), outcome);
    feed(std::string(100000, '{'), outcome);
    std::string nested;
    for (int i = 0; i < 5000; ++i)
        nested += "- ";
    feed(nested + "1\n", outcome);
    // An alias bomb: each level doubles the described tree.
    std::string bomb = "a0: &a0 [1, 1]\n";
    for (int i = 1; i < 40; ++i)
        bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) + ", *a" +
                std::to_string(i - 1) + "]\n";
    feed(bomb + test::replaced(test::kFormatA, "randomness: [0, 0, 0]", "randomness: *a39"), outcome);
    feed(std::string("\xef\xbb\xbf") + test::kFormatA, outcome);  // UTF-8 byte order mark
    feed(std::string(3, '\xff') + test::kFormatA, outcome);
    EXPECT_EQ(outcome.scenarios + outcome.errors, 6);
}
