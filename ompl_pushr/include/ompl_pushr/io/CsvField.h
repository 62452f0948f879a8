#ifndef OMPL_PUSHR_IO_CSV_FIELD_H
#define OMPL_PUSHR_IO_CSV_FIELD_H

#include <string>

namespace ompl_pushr
{
    /** \brief \e text as one CSV field (RFC 4180): as it is, or in double quotes with quotes doubled when it
        holds a comma, a quote or a line break. */
    inline std::string csvField(const std::string &text)
    {
        if (text.find_first_of(",\"\r\n") == std::string::npos)
            return text;
        std::string quoted = "\"";
        for (const char c : text)
            quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
        return quoted + "\"";
    }
}  // namespace ompl_pushr

#endif
