#ifndef OMPL_PUSHR_TESTS_SCENARIO_TEST_SUPPORT_H
#define OMPL_PUSHR_TESTS_SCENARIO_TEST_SUPPORT_H

#include <string>

#include <gtest/gtest.h>

#include "support/TestData.h"

namespace ompl_pushr::test
{
    /** A small valid format A scenario that the error tests mutate one key at a time. */
    inline const std::string kFormatA = R"(num_agent: 2
num_waypoint: 2
scale: 2
minx: 0
miny: 0
maxx: 4
maxy: 6
randomness: [0, 0, 0]
car1:
  start: [0, 0, 1.5708]
  waypoints: [[1, 4, 1.5708], [4, 6, 0]]
car2:
  start: [4, 0, 1.5708]
  waypoints: [[3, 4, 1.5708], [0, 6, 3.1415]]
)";

    /** The same problem in format B, with a third task. */
    inline const std::string kFormatB = R"(num_agent: 2
num_task: 3
num_waypoint: 2
scale: 2
minx: 0
miny: 0
maxx: 4
maxy: 6
randomness: [0, 0, 0]
car1: [0, 0, 1.5708]
car2: [4, 0, 1.5708]
task1: [[1, 4, 1.5708], [4, 6, 0]]
task2: [[3, 4, 1.5708], [0, 6, 3.1415]]
task3: [[2, 2, 0], [2, 5, 1.5708]]
)";

    /** \e text with the single occurrence of \e from replaced by \e to (fails the test if absent). */
    inline std::string replaced(const std::string &text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << "test fixture lacks '" << from << "'";
        if (at == std::string::npos)
            return text;
        EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' is ambiguous";
        return text.substr(0, at) + to + text.substr(at + from.size());
    }
}  // namespace ompl_pushr::test

#endif
