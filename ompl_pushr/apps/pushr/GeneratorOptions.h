#ifndef OMPL_PUSHR_APPS_PUSHR_GENERATOR_OPTIONS_H
#define OMPL_PUSHR_APPS_PUSHR_GENERATOR_OPTIONS_H

// The command-line options of the scenario generator, shared by `pushr generate` and benchmarks/pushr_stress
// so that both read a setting the same way: counts and lengths as "N" or "MIN-MAX", strictly parsed.
#include <istream>
#include <sstream>
#include <string>

#include <boost/program_options.hpp>

#include "StrictOptions.h"
#include "ompl_pushr/scenario/ScenarioGenerator.h"

namespace ompl_pushr
{
    /** Boost.Program_options instantiates its default parser (boost::lexical_cast) for every value type, so the
        span types need a stream reader; StrictSpan::xparse() does the parsing, this one is never used. */
    inline std::istream &operator>>(std::istream &in, CountRange &)
    {
        return in.setstate(std::ios::failbit), in;
    }
    inline std::istream &operator>>(std::istream &in, LengthRange &)
    {
        return in.setstate(std::ios::failbit), in;
    }
}  // namespace ompl_pushr

namespace ompl_pushr::cli
{
    /** \brief A Boost.Program_options value "N" or "MIN-MAX" of numbers in \e limits, stored as a
        CountRange or LengthRange (\e Span) whose current value is the default. */
    template <typename T, typename Span>
    class StrictSpan : public boost::program_options::typed_value<Span>
    {
    public:
        StrictSpan(Span *store, Range<T> limits) : boost::program_options::typed_value<Span>(store), limits_(limits)
        {
            std::ostringstream shown;
            shown << +store->min;
            if (store->max != store->min)
                shown << "-" << +store->max;
            this->default_value(*store, shown.str());
        }

        void xparse(boost::any &valueStore, const std::vector<std::string> &tokens) const override
        {
            const std::string token = tokens.empty() ? std::string() : tokens.front();
            const std::string::size_type dash = token.find('-', 1);
            const std::optional<T> low = parseNumber<T>(token.substr(0, dash));
            const std::optional<T> high = dash == std::string::npos ? low : parseNumber<T>(token.substr(dash + 1));
            if (!low || !high || !limits_.contains(*low) || !limits_.contains(*high) || *high < *low)
                throw invalidValue(token, "N or MIN-MAX with MIN <= MAX, each " + limits_.describe());
            Span span;
            span.min = *low;
            span.max = *high;
            valueStore = span;
        }

    private:
        Range<T> limits_;
    };

    /** \brief Declares the generator's options through \e add (options_description::add_options() or
        CommandLine::add()), storing into \e settings (its values are the defaults); \e scale and \e format
        receive the words, to be applied by applyGeneratorChoices(). */
    inline void addGeneratorOptions(boost::program_options::options_description_easy_init add,
                                    ScenarioGeneratorSettings &settings, std::string &scale, std::string &format)
    {
        add("robots", new StrictSpan<std::size_t, CountRange>(&settings.robots, Range<std::size_t>::between(1, 8)),
            "robots per scenario, N or MIN-MAX")(
            "blocks", new StrictSpan<std::size_t, CountRange>(&settings.blocks, Range<std::size_t>::between(1, 8)),
            "blocks per scenario, N or MIN-MAX")(
            "width", new StrictSpan<double, LengthRange>(&settings.width, Range<double>::between(2.0, 20.0)),
            "workspace width (x), metres, in steps of 0.5 m")(
            "height", new StrictSpan<double, LengthRange>(&settings.height, Range<double>::between(2.0, 20.0)),
            "workspace height (y), metres, in steps of 0.5 m")("scale", cli::choice(&scale, {"2", "4", "mixed"}),
                                                               "scale (grid cells per metre): 2, 4 or mixed")(
            "obstacles",
            new StrictSpan<std::size_t, CountRange>(&settings.obstacles, Range<std::size_t>::between(0, 20)),
            "box obstacles per scenario, N or MIN-MAX")(
            "format", cli::choice(&format, {"A", "B", "mixed"}),
            "file format: A (per-car waypoints), B (cars + tasks) or mixed")(
            "goal-spacing", cli::number(&settings.goalSpacing, Range<double>::between(0.8, 5.0)),
            "least distance between two goals, metres; a number from 0.8 to 5")(
            "block-spacing", cli::number(&settings.blockSpacing, Range<double>::between(0.8, 5.0)),
            "least distance between two block starts, and a start and another goal, metres; a number from 0.8 "
            "to 5")("start-spacing", cli::number(&settings.startSpacing, Range<double>::between(0.7, 5.0)),
                    "least distance between two robot starts, metres; a number from 0.7 to 5")(
            "push-length", new StrictSpan<double, LengthRange>(&settings.pushLength, Range<double>::between(1.0, 6.0)),
            "length of each push, metres, N or MIN-MAX")(
            "close-goals", cli::number(&settings.closeGoalProbability, Range<double>::between(0.0, 1.0)),
            "probability that a goal is drawn right next to an earlier one; a number from 0 to 1");
    }

    /** \brief Applies the --scale and --format words to \e settings. */
    inline void applyGeneratorChoices(ScenarioGeneratorSettings &settings, const std::string &scale,
                                      const std::string &format)
    {
        settings.scales = scale == "mixed" ? std::vector<double>{2.0, 4.0} : std::vector<double>{std::stod(scale)};
        settings.formats = format == "A"   ? std::vector<ScenarioFormat>{ScenarioFormat::PerCarWaypoints}
                           : format == "B" ? std::vector<ScenarioFormat>{ScenarioFormat::CarsAndTasks}
                                           : std::vector<ScenarioFormat>{ScenarioFormat::PerCarWaypoints,
                                                                         ScenarioFormat::CarsAndTasks};
    }

    /** \brief The settings as one line, for file headers and reports. */
    inline std::string describeGeneratorSettings(const ScenarioGeneratorSettings &settings, const std::string &scale,
                                                 const std::string &format)
    {
        std::ostringstream out;
        out << "--robots " << settings.robots.min << "-" << settings.robots.max << " --blocks " << settings.blocks.min
            << "-" << settings.blocks.max << " --width " << settings.width.min << "-" << settings.width.max
            << " --height " << settings.height.min << "-" << settings.height.max << " --scale " << scale
            << " --obstacles " << settings.obstacles.min << "-" << settings.obstacles.max << " --format " << format
            << " --goal-spacing " << settings.goalSpacing << " --block-spacing " << settings.blockSpacing
            << " --start-spacing " << settings.startSpacing << " --push-length " << settings.pushLength.min << "-"
            << settings.pushLength.max << " --close-goals " << settings.closeGoalProbability;
        return out.str();
    }
}  // namespace ompl_pushr::cli

#endif
