#include "io/atomic_file.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

namespace wmr {

namespace {

/// Removes FILE.tmp-PID files that a killed writer of the same file left, when PID is no longer a
/// process. A live PID (the writer still at work, or a reused number) is left alone; so is every
/// other name. Failures are ignored: this only tidies.
void removeStaleTemporaries(const std::filesystem::path& file) {
  const std::string prefix = file.filename().string() + ".tmp-";
  std::error_code ec;
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    pid_t pid = 0;
    const char* first = name.data() + prefix.size();
    const char* last = name.data() + name.size();
    const auto [end_of_number, parse_error] = std::from_chars(first, last, pid);
    if (parse_error != std::errc() || end_of_number != last || pid <= 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    std::error_code remove_error;
    std::filesystem::remove(it->path(), remove_error);
  }
}

}  // namespace

void writeFileAtomic(const std::filesystem::path& file, const std::string& content) {
  const std::string name = file.string();
  removeStaleTemporaries(file);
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
