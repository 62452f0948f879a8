#include "ompl_pushr/io/InputError.h"

namespace ompl_pushr
{
    namespace
    {
        std::string formatMessage(const std::string &file, const std::string &key, const std::string &problem,
                                  const std::string &value)
        {
            std::string message = file.empty() ? std::string("<input>") : file;
            if (!key.empty())
                message += ": " + key;
            message += ": " + problem;
            if (!value.empty())
                message += " (got " + value + ")";
            return message;
        }
    }  // namespace

    InputError::InputError(std::string file, std::string key, std::string problem, std::string value)
      : std::runtime_error(formatMessage(file, key, problem, value))
      , file_(std::move(file))
      , key_(std::move(key))
      , problem_(std::move(problem))
      , value_(std::move(value))
    {
    }
}  // namespace ompl_pushr
