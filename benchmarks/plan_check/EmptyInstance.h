#ifndef OMPL_PUSHR_BENCHMARKS_PLAN_CHECK_EMPTY_INSTANCE_H
#define OMPL_PUSHR_BENCHMARKS_PLAN_CHECK_EMPTY_INSTANCE_H

#include <cstdint>
#include <string>

namespace ompl_pushr::benchmark
{
    /** \brief An obstacle-free CL-CBS benchmark instance (APRIL-ZJU/CL-CBS format) of \e agents cars on a
        \e size x \e size map: integer starts and goals at least \e spacing metres from every other start
        (goal), headings from {0, 1.57, 3.14, -1.57} as in the benchmark's own files, drawn from a
        std::mt19937 seeded with \e seed (same seed, same file). With \e goalRadius > 0 every goal lies within
        that many metres of its car's start (local trips; 0: anywhere on the map). Throws std::runtime_error if
        the map is too small for that many cars or the file cannot be written. */
    void writeEmptyClcbsInstance(const std::string &path, unsigned agents, unsigned size, std::uint32_t seed,
                                 double goalRadius = 0.0, double spacing = 8.0);
}  // namespace ompl_pushr::benchmark

#endif
