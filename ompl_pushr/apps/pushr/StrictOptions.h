#ifndef OMPL_PUSHR_APPS_PUSHR_STRICT_OPTIONS_H
#define OMPL_PUSHR_APPS_PUSHR_STRICT_OPTIONS_H

// Strictly parsed option values on top of Boost.Program_options, for pushr and the benchmark programs.
//
// Boost reads `--trials -1` into an unsigned as 4294967295 and `--time-limit nan` as NaN. The values
// here parse the whole token themselves and check it against a Range, so a bad value is a usage error
// (pushr exits 2) that names the option and what it allows:
//
//     std::size_t trials = 100;
//     options.add_options()("trials", number(&trials, Range<std::size_t>::between(1, limits::kMaxTrials)),
//                           "number of trials");
//     -> "--trials -1: must be a whole number from 1 to 1000000"
//
// number() takes the variable's current value as the default shown by --help. choice() does the same
// for a string among fixed words. A pushr subcommand gets these through CommandLine (CommandLine.h),
// which also declares its input and output files; a benchmark uses them directly.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include <boost/program_options.hpp>

namespace ompl_pushr::cli
{
    /** \brief The values a numeric option allows: [low, high], the lower end optionally open; whole
        numbers for integer types; never NaN; infinity only if \e infinityAllowed (then it, and every
        value at or above \e high, means "no limit"). */
    template <typename T>
    struct Range
    {
        T low{};
        T high{std::numeric_limits<T>::max()};
        bool lowOpen{false};
        bool infinityAllowed{false};

        /** \brief low <= value <= high. */
        static Range between(T low, T high) { return {low, high, false, false}; }
        /** \brief low <= value. */
        static Range atLeast(T low) { return {low, std::numeric_limits<T>::max(), false, false}; }
        /** \brief low < value. */
        static Range above(T low) { return {low, std::numeric_limits<T>::max(), true, false}; }
        /** \brief low < value <= high. */
        static Range aboveUpTo(T low, T high) { return {low, high, true, false}; }
        /** \brief A time limit in seconds: > 0; infinity and anything at or above \e unlimited mean
            no limit. */
        static Range seconds(T unlimited) { return {T(0), unlimited, true, true}; }

        bool contains(T value) const
        {
            if constexpr (std::is_floating_point_v<T>)
                if (std::isnan(value) || (std::isinf(value) && !infinityAllowed))
                    return false;
            if (lowOpen ? !(value > low) : !(value >= low))
                return false;
            return infinityAllowed || value <= high;
        }

        /** \brief "a whole number from 1 to 1000000", "a number > 0 (inf = no limit)", ... */
        std::string describe() const
        {
            std::ostringstream out;
            out << (std::is_integral_v<T> ? "a whole number " : (infinityAllowed ? "a number " : "a finite number "));
            const bool bounded = high != std::numeric_limits<T>::max();
            if (infinityAllowed)
                out << (lowOpen ? "> " : ">= ") << +low << " (inf, or " << +high << " and more, = no limit)";
            else if (bounded && !lowOpen)
                out << "from " << +low << " to " << +high;
            else if (bounded)
                out << "in (" << +low << ", " << +high << "]";
            else
                out << (lowOpen ? "> " : ">= ") << +low;
            return out.str();
        }
    };

    /** \brief The whole token as a T, or nothing: no trailing text, no wrap-around of negative numbers into
        unsigned types, no out-of-range values; "inf" and "nan" are numbers (Range decides on them). */
    template <typename T>
    std::optional<T> parseNumber(const std::string &token)
    {
        const char *begin = token.data();
        const char *end = begin + token.size();
        if (begin != end && *begin == '+')  // from_chars takes no '+'
            ++begin;
        if (begin == end || (std::is_unsigned_v<T> && *begin == '-'))
            return std::nullopt;
        T value{};
        const auto [stop, error] = std::from_chars(begin, end, value);
        if (error != std::errc() || stop != end)
            return std::nullopt;
        return value;
    }

    /** \brief The exception of a bad value: "--option value: must be RANGE". */
    inline boost::program_options::error_with_option_name invalidValue(const std::string &token,
                                                                       const std::string &requirement)
    {
        // Boost fills in %canonical_option% when the error passes through its parser.
        return boost::program_options::error_with_option_name(
            "%canonical_option% " + (token.empty() ? std::string("''") : token) + ": must be " + requirement, "",
            token);
    }

    /** \brief A Boost.Program_options value of type T parsed by parseNumber() and checked against a Range. */
    template <typename T>
    class StrictNumber : public boost::program_options::typed_value<T>
    {
    public:
        StrictNumber(T *store, Range<T> range) : boost::program_options::typed_value<T>(store), range_(range) {}

        void xparse(boost::any &valueStore, const std::vector<std::string> &tokens) const override
        {
            const std::string token = tokens.empty() ? std::string() : tokens.front();
            const std::optional<T> value = parseNumber<T>(token);
            if (!value || !range_.contains(*value))
                throw invalidValue(token, range_.describe());
            valueStore = *value;
        }

    private:
        Range<T> range_;
    };

    /** \brief A strictly parsed number stored in \e store, whose current value is the default. */
    template <typename T>
    StrictNumber<T> *number(T *store, Range<T> range)
    {
        auto *value = new StrictNumber<T>(store, range);
        std::ostringstream shown;  // 0.05, not Boost's 0.050000000000000003
        shown << +*store;
        value->default_value(*store, shown.str());
        return value;
    }

    /** \brief A Boost.Program_options string value restricted to fixed words. */
    class StrictChoice : public boost::program_options::typed_value<std::string>
    {
    public:
        StrictChoice(std::string *store, std::vector<std::string> allowed)
            : boost::program_options::typed_value<std::string>(store), allowed_(std::move(allowed))
        {
        }

        void xparse(boost::any &valueStore, const std::vector<std::string> &tokens) const override
        {
            const std::string token = tokens.empty() ? std::string() : tokens.front();
            if (std::find(allowed_.begin(), allowed_.end(), token) == allowed_.end())
            {
                std::string words;
                for (std::size_t i = 0; i < allowed_.size(); ++i)
                    words += (i == 0 ? "" : (i + 1 == allowed_.size() ? " or " : ", ")) + allowed_[i];
                throw invalidValue(token, words);
            }
            valueStore = token;
        }

    private:
        std::vector<std::string> allowed_;
    };

    /** \brief One of \e allowed, stored in \e store, whose current value is the default. */
    inline StrictChoice *choice(std::string *store, std::vector<std::string> allowed)
    {
        auto *value = new StrictChoice(store, std::move(allowed));
        value->default_value(*store);
        return value;
    }

    /** \brief \e requested worker threads, lowered (with a warning on stderr naming \e program) to the
        machine's hardware threads. */
    inline unsigned usableJobs(unsigned requested, const std::string &program)
    {
        const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
        if (requested <= cores)
            return requested;
        std::cerr << program << ": warning: --jobs " << requested << " is more than the " << cores
                  << " hardware threads; using " << cores << "\n";
        return cores;
    }
}  // namespace ompl_pushr::cli

#endif
