#ifndef OMPL_PUSHR_IO_DETAIL_YAML_READING_H
#define OMPL_PUSHR_IO_DETAIL_YAML_READING_H

#include <cstddef>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

// What the YAML readers of the io library share to name the offending key and quote the offending
// value in an InputError. Private to the library: it is how we word messages, not an API.
namespace ompl_pushr::detail
{
    /** \brief Values quoted in messages are cut to this many characters to keep messages on one line. */
    constexpr std::size_t kMaxQuotedChars = 60;

    /** \brief The flow-style text of a node on one line, cut to kMaxQuotedChars (plus "..."). A bounded
        walk rather than YAML::Dump, because aliases let a tiny file describe an exponentially large
        tree. */
    std::string describeNode(const YAML::Node &node);

    /** \brief A number as messages quote it: six significant digits. */
    std::string formatNumber(double value);

    /** \brief The key path of a mapping entry: "parent.name", or "name" at the top level. */
    std::string memberKey(const std::string &parent, const std::string &name);

    /** \brief The key path of a sequence element: "sequence[index]". */
    std::string elementKey(const std::string &sequence, std::size_t index);

    /** \brief A scalar's number as YAML 1.2 writes it (including .inf and .nan), independent of the C
        locale; std::nullopt if the text is not a number. Out-of-range magnitudes become +-inf. */
    std::optional<double> parseYamlNumber(const std::string &text);
}  // namespace ompl_pushr::detail

#endif
