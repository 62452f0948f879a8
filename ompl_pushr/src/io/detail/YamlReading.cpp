#include "YamlReading.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <sstream>

namespace ompl_pushr::detail
{
    namespace
    {
        void describeInto(const YAML::Node &node, std::string &out)
        {
            if (out.size() > kMaxQuotedChars)
                return;
            if (!node.IsDefined() || node.IsNull())
            {
                out += "null";
                return;
            }
            if (node.IsScalar())
            {
                // Block scalars may span lines; messages stay on one.
                std::string text = node.Scalar().empty() ? std::string("''") : node.Scalar();
                std::replace_if(
                    text.begin(), text.end(), [](unsigned char c) { return std::iscntrl(c) != 0; }, ' ');
                out += text;
                return;
            }
            const bool isMap = node.IsMap();
            out += isMap ? "{" : "[";
            bool first = true;
            for (const auto &item : node)
            {
                if (out.size() > kMaxQuotedChars)
                    break;
                if (!first)
                    out += ", ";
                first = false;
                if (isMap)
                {
                    describeInto(item.first, out);
                    out += ": ";
                    describeInto(item.second, out);
                }
                else
                    describeInto(item, out);
            }
            out += isMap ? "}" : "]";
        }
    }  // namespace

    std::string describeNode(const YAML::Node &node)
    {
        std::string out;
        describeInto(node, out);
        if (out.size() > kMaxQuotedChars)
            out = out.substr(0, kMaxQuotedChars) + "...";
        return out;
    }

    std::string formatNumber(double value)
    {
        std::ostringstream out;
        out.precision(6);
        out << value;
        return out.str();
    }

    std::string memberKey(const std::string &parent, const std::string &name)
    {
        return parent.empty() ? name : parent + "." + name;
    }

    std::string elementKey(const std::string &sequence, std::size_t index)
    {
        return sequence + "[" + std::to_string(index) + "]";
    }

    std::optional<double> parseYamlNumber(const std::string &text)
    {
        std::string lower(text);
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (lower == ".inf" || lower == "+.inf")
            return std::numeric_limits<double>::infinity();
        if (lower == "-.inf")
            return -std::numeric_limits<double>::infinity();
        if (lower == ".nan")
            return std::numeric_limits<double>::quiet_NaN();
        const char *begin = text.data();
        const char *end = begin + text.size();
        // from_chars takes no leading '+', which YAML allows.
        if (begin != end && *begin == '+' && end - begin > 1 && begin[1] != '-')
            ++begin;
        double value = 0.0;
        const auto [stop, error] = std::from_chars(begin, end, value);
        if (stop != end || begin == end)
            return std::nullopt;
        if (error == std::errc::result_out_of_range)
            return *begin == '-' ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
        if (error != std::errc())
            return std::nullopt;
        return value;
    }
}  // namespace ompl_pushr::detail
