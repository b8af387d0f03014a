#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace wmr {

void writeFileAtomic(const std::filesystem::path& file, const std::string& content) {
  const std::string name = file.string();
  // A name unique to this process in the target folder, so rename() stays on one file system.
  std::filesystem::path temp = file;
  temp += ".tmp-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error(name + ": cannot write (" + std::strerror(errno) + ")");
  const std::size_t written = std::fwrite(content.data(), 1, content.size(), f);
  const int write_errno = errno;
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (written != content.size() || !flushed || !closed) {
    std::remove(temp.c_str());
    throw std::runtime_error(name + ": cannot write (" + std::strerror(write_errno ? write_errno : EIO) + ")");
  }
  std::error_code ec;
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw std::runtime_error(name + ": cannot write (" + ec.message() + ")");
  }
}

}  // namespace wmr
