#ifndef OMPL_PUSHR_SCENARIO_SCENARIO_GENERATOR_H
#define OMPL_PUSHR_SCENARIO_SCENARIO_GENERATOR_H

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief A closed range [min, max] of whole numbers. */
    struct CountRange
    {
        std::size_t min{0};
        std::size_t max{0};
    };

    /** \brief A closed range [min, max] of reals. */
    struct LengthRange
    {
        double min{0.0};
        double max{0.0};
    };

    /** \brief What ScenarioGenerator draws from: each scenario picks its robot and block counts, workspace
        size, scale, obstacle count and file format uniformly from these, then places everything by the
        rules of ScenarioGenerator::rules(); a drawn combination that leaves no room for them (4 robots, 4
        blocks and 4 obstacles in 3 x 4 m) is drawn again, so crowded combinations are somewhat rarer. The defaults
       cover the ranges of issue 10: 2-4 robots, 2-4 blocks, workspaces from 3 x 4 m to 6 x 8 m, scale 2 or 4, 0-4 box
       obstacles, both formats, goals as close as 0.8 m, pushes of 1.5-3 m. */
    struct ScenarioGeneratorSettings
    {
        CountRange robots{2, 4};
        CountRange blocks{2, 4};
        /** \brief Workspace width (x) and height (y), metres; drawn in steps of 0.5 m. */
        LengthRange width{3.0, 6.0};
        LengthRange height{4.0, 8.0};
        /** \brief The scales to pick from (grid cells per metre, CL-CBS steps per second). */
        std::vector<double> scales{2.0, 4.0};
        CountRange obstacles{0, 4};
        /** \brief The file formats to pick from (PerCarWaypoints = A, CarsAndTasks = B). */
        std::vector<ScenarioFormat> formats{ScenarioFormat::PerCarWaypoints, ScenarioFormat::CarsAndTasks};
        /** \brief Least distance between two block goals, metres. */
        double goalSpacing{0.8};
        /** \brief Least distance between two block starts, and between a block's start and another's goal, m. */
        double blockSpacing{1.0};
        /** \brief Least distance between two robot starts (rear axles), metres. */
        double startSpacing{1.0};
        /** \brief Length of every push, metres (the pushing car's path from contact to delivery). */
        LengthRange pushLength{1.5, 3.0};
        /** \brief Probability that a goal is drawn right next to an earlier one (goalSpacing to
            goalSpacing + 0.3 m away), so that goals close together are common, not rare. */
        double closeGoalProbability{0.35};
        /** \brief Side of every block, metres. */
        double blockSize{0.1};
        /** \brief Start perturbation written to the files' `randomness` (the paper's 0.05 m). */
        StartPerturbation randomness{0.05, 0.05, 0.0};

        /** \brief Why these settings cannot be used (a range upside down, a spacing below its floor, ...):
            one line, or "" if they are fine. */
        std::string problem() const;
    };

    /** \brief ScenarioGenerator found no placement satisfying its rules within its attempts (settings too
        tight for the workspace, e.g. many obstacles in a 3 x 4 m workspace). */
    class ScenarioGenerationError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /** \brief Writes random PuSHR scenarios of the paper's kind that a competent planner and controller can
        solve: robots on the workspace border facing in, blocks with room to approach them straight, pushes
        along paths a pushing car can follow with margin, and no push or approach blocked by another
        block's start or goal, a parked robot, or an obstacle, whatever order the blocks are delivered in
        (rules()). Deterministic: scenario \e index of \e seed depends on (settings, seed, index) only, not on
        how many are generated or on the platform (its own uniform draws from std::mt19937_64), and every
        value is rounded to what the file writes (millimetres, milliradians), so a scenario written and read
        back is the same. */
    class ScenarioGenerator
    {
    public:
        /** \brief Throws std::invalid_argument with ScenarioGeneratorSettings::problem() if the settings are
            unusable. */
        explicit ScenarioGenerator(ScenarioGeneratorSettings settings = {});

        /** \brief Scenario \e index of the set of \e seed, named scenarioName(seed, index). Throws
            ScenarioGenerationError if no placement satisfying the rules is found. */
        Scenario generate(std::uint64_t seed, std::size_t index) const;

        /** \brief Scenarios 0 .. count-1 of the set of \e seed. */
        std::vector<Scenario> generateSet(std::uint64_t seed, std::size_t count) const;

        /** \brief "gen<seed>_<index>", the index zero-padded to 4 digits. */
        static std::string scenarioName(std::uint64_t seed, std::size_t index);

        /** \brief The placement rules, as text for a --help (one rule per line). */
        static std::string rules();

        const ScenarioGeneratorSettings &settings() const { return settings_; }

    private:
        ScenarioGeneratorSettings settings_;
    };
}  // namespace ompl_pushr

#endif
