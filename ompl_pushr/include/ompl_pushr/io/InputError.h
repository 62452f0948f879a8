#ifndef OMPL_PUSHR_IO_INPUT_ERROR_H
#define OMPL_PUSHR_IO_INPUT_ERROR_H

#include <stdexcept>
#include <string>

namespace ompl_pushr
{
    /** \brief Bad user input: names the file, the key (a dotted path such as "car2.start[1]") and the
        offending value, so that the message alone tells the user what to fix. what() is one line
        "FILE: KEY: PROBLEM (got VALUE)"; the parts are kept for tests and JSON output. */
    class InputError : public std::runtime_error
    {
    public:
        InputError(std::string file, std::string key, std::string problem, std::string value = "");

        const std::string &file() const { return file_; }
        const std::string &key() const { return key_; }
        const std::string &problem() const { return problem_; }
        const std::string &value() const { return value_; }

    private:
        std::string file_;
        std::string key_;
        std::string problem_;
        std::string value_;
    };
}  // namespace ompl_pushr

#endif
