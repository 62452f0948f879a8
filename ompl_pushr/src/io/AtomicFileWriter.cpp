#include "ompl_pushr/io/AtomicFileWriter.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <unistd.h>

namespace ompl_pushr
{
    AtomicFileWriter::AtomicFileWriter(std::string path)
      : path_(std::move(path)), temporaryPath_(path_ + ".tmp." + std::to_string(::getpid()))
    {
        out_.open(temporaryPath_, std::ios::out | std::ios::trunc);
        if (!out_)
            throw std::runtime_error(path_ + ": cannot open for writing: " + std::strerror(errno));
    }

    AtomicFileWriter::~AtomicFileWriter()
    {
        if (!committed_)
        {
            out_.close();
            std::remove(temporaryPath_.c_str());
        }
    }

    void AtomicFileWriter::commit()
    {
        out_.flush();
        const bool written = static_cast<bool>(out_);
        out_.close();
        if (!written || std::rename(temporaryPath_.c_str(), path_.c_str()) != 0)
        {
            std::remove(temporaryPath_.c_str());
            throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
        }
        committed_ = true;
    }

    void writeFileAtomically(const std::string &path, const std::string &content)
    {
        AtomicFileWriter writer(path);
        writer.stream() << content;
        writer.commit();
    }
}  // namespace ompl_pushr
