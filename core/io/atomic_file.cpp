#include "io/atomic_file.hpp"

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

namespace wmr {

namespace {

/// Removes the FILE.tmp-PID files that killed writers of the same file left (leftByAKilledWriter);
/// anything else is left alone, and failures are ignored: this only tidies.
void removeStaleTemporaries(const std::filesystem::path& file) {
  const std::string prefix = file.filename().string() + ".tmp-";
  std::error_code ec;
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::optional<long> pid = leftoverPid(it->path().filename().string(), prefix);
    if (!pid) continue;
    std::error_code stat_error;
    if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(it->path(), stat_error))) continue;
    const auto modified = std::filesystem::last_write_time(it->path(), stat_error);
    if (stat_error || !leftByAKilledWriter(*pid, modified)) continue;
    std::error_code remove_error;
    std::filesystem::remove(it->path(), remove_error);
  }
}

}  // namespace

std::optional<long> leftoverPid(std::string_view name, std::string_view prefix) {
  if (name.size() <= prefix.size() || name.substr(0, prefix.size()) != prefix) return std::nullopt;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size();
  if (*first == '0') return std::nullopt;  // getpid() never writes a leading zero
  long pid = 0;
  const auto [end, error] = std::from_chars(first, last, pid);
  if (error != std::errc() || end != last || pid <= 0 || pid == ::getpid()) return std::nullopt;
  return pid;
}

bool leftByAKilledWriter(long pid, std::filesystem::file_time_type newest) {
  constexpr auto kIdle = std::chrono::minutes(10);
  if (std::filesystem::file_time_type::clock::now() - newest < kIdle) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;  // alive, or not ours to judge: kept
}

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
