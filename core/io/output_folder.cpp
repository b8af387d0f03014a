#include "io/output_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>

#include "common/value_check.hpp"
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>


namespace wmr {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kChunk = std::size_t{1} << 20;

/// The folder writes in progress: their temporaries (a staging folder, or after a swap the folder
/// that holds the earlier set), and whether a signal's watcher has abandoned them. Every change to
/// the file system below is made holding the lock, one chunk at a time, so abandoning waits for
/// at most one chunk and nothing is created after it.
struct Writes {
  std::mutex mutex;
  bool abandoned = false;
  std::vector<fs::path> temporaries;
};

Writes& writes() {
  static Writes* w = new Writes;  // never destroyed: a watcher may abandon during exit
  return *w;
}

class Guard {
 public:
  Guard() : lock_(writes().mutex) {
    if (writes().abandoned) throw std::runtime_error("the run was stopped: nothing more is written");
  }

 private:
  std::lock_guard<std::mutex> lock_;
};

void addTemporary(const fs::path& p) { writes().temporaries.push_back(p); }  // caller holds the lock
void dropTemporary(const fs::path& p) {
  auto& t = writes().temporaries;
  t.erase(std::remove(t.begin(), t.end(), p), t.end());
}

std::string quoted(const fs::path& p) { return "'" + shortened(p.string()) + "'"; }

std::optional<long> stagingPid(const std::string& name, const std::string& folder_name) {
  for (const char* kind : {".wmr-new-", ".wmr-old-"})
    if (const std::optional<long> pid = leftoverPid(name, "." + folder_name + kind)) return pid;
  return std::nullopt;
}

/// Staging siblings that killed runs left (leftByAKilledWriter, over everything in them).
void removeStaleSiblings(const fs::path& folder) {
  std::error_code ec;
  const std::string folder_name = folder.filename().string();
  for (fs::directory_iterator it(folder.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::optional<long> pid = stagingPid(it->path().filename().string(), folder_name);
    if (!pid) continue;
    std::error_code e;
    if (!fs::is_directory(fs::symlink_status(it->path(), e))) continue;
    auto newest = fs::last_write_time(it->path(), e);
    for (fs::directory_iterator f(it->path(), e), fend; !e && f != fend; f.increment(e))
      newest = std::max(newest, fs::last_write_time(f->path(), e));
    if (e || !leftByAKilledWriter(*pid, newest)) continue;
    fs::remove_all(it->path(), e);
  }
}

/// The names an earlier run left, from its manifest; empty when there is none.
std::set<std::string> manifestNames(const fs::path& folder, bool* found) {
  std::set<std::string> names;
  std::ifstream in(folder / kRunManifestName);
  *found = static_cast<bool>(in);
  if (!in) return names;
  std::string line;
  std::getline(in, line);  // the header
  for (std::size_t n = 0; std::getline(in, line) && n < 1000000; ++n)
    if (!line.empty()) names.insert(line);
  return names;
}

bool isOutputExtension(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".csv" || ext == ".md" || ext == ".json" || ext == ".png" || ext == ".svg" || ext == ".pdf";
}

/// True when `child` is `folder` or lies inside it (both absolute and normal).
bool within(const fs::path& child, const fs::path& folder) {
  auto c = child.begin();
  for (auto f = folder.begin(); f != folder.end(); ++f, ++c) {
    if (f->empty()) continue;  // a trailing separator
    if (c == child.end() || *c != *f) return false;
  }
  return true;
}

void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

/// Writes one file of the staging folder in chunks, each under the lock; fsyncs it.
void writeStagedFile(const fs::path& file, const fs::path& shown, const std::string& content) {
  int fd = -1;
  {
    Guard guard;
    fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  }
  if (fd < 0) throw std::runtime_error(shortened(shown.string()) + ": cannot write (" + systemReason(errno) + ")");
  int error = 0;
  try {
    for (std::size_t at = 0; at < content.size() && error == 0;) {
      Guard guard;
      const std::size_t n = std::min(kChunk, content.size() - at);
      const ssize_t w = ::write(fd, content.data() + at, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) error = w < 0 ? errno : EIO;
      else at += static_cast<std::size_t>(w);
    }
    if (error == 0 && ::fsync(fd) != 0) error = errno;
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) throw std::runtime_error(shortened(shown.string()) + ": cannot write (" + systemReason(error) + ")");
}

void removeGuarded(const fs::path& folder) {
  std::error_code ec;
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) entries.push_back(it->path());
  for (const fs::path& e : entries) {
    Guard guard;
    fs::remove_all(e, ec);
  }
  Guard guard;
  fs::remove_all(folder, ec);
  dropTemporary(folder);
}

}  // namespace

fs::path stagingSibling(const fs::path& folder, const char* kind, long pid) {
  return folder.parent_path() / ("." + folder.filename().string() + ".wmr-" + kind + "-" + std::to_string(pid));
}

fs::path checkOutputFolder(const fs::path& out_dir) {
  if (out_dir.empty()) throw std::invalid_argument("--out: expected a folder, got an empty name");
  std::error_code ec;
  fs::path folder = fs::absolute(out_dir, ec).lexically_normal();
  if (ec) throw std::invalid_argument("--out: " + quoted(out_dir) + ": " + ec.message());
  if (folder.filename().empty()) folder = folder.parent_path();
  if (folder == folder.root_path() || folder.filename() == "..")
    throw std::invalid_argument("--out: " + quoted(out_dir) + " cannot be an output folder (a run replaces its folder whole)");
  const fs::file_status link = fs::symlink_status(folder, ec);
  if (fs::is_symlink(link)) {
    // The folder the link names is the one written; the link stays.
    folder = fs::canonical(folder, ec);
    if (ec) throw std::invalid_argument("--out: " + quoted(out_dir) + " is a link to nothing (" + ec.message() + ")");
  }
  const fs::file_status status = fs::status(folder, ec);
  std::error_code cwd_error, folder_error;
  const fs::path cwd = fs::canonical(fs::current_path(cwd_error), cwd_error);
  const fs::path real = fs::exists(status) ? fs::canonical(folder, folder_error) : fs::path();
  if (!cwd_error && !folder_error && !real.empty() && within(cwd, real))
    throw std::invalid_argument("--out: " + quoted(out_dir) +
                                " is the current folder or holds it; a run replaces its output folder whole, so name a "
                                "folder of its own (e.g. --out out)");
  if (fs::exists(status) && !fs::is_directory(status))
    throw std::invalid_argument("--out: " + quoted(out_dir) + " is a file, not a folder");
  if (fs::is_directory(status)) {
    bool has_manifest = false;
    const std::set<std::string> listed = manifestNames(folder, &has_manifest);
    bool has_report = false;
    std::string foreign;
    const char* why = "";
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name == kRunManifestName) continue;
      std::error_code e;
      const bool regular = fs::is_regular_file(fs::symlink_status(it->path(), e));
      if (has_manifest ? listed.count(name) != 0 && regular
                       : regular && (isOutputExtension(it->path()) || name.find(".tmp-") != std::string::npos)) {
        has_report = has_report || name == "report.json" || name == "compare.json";
        continue;
      }
      if (foreign.empty() || name < foreign) {
        foreign = name;
        why = !regular ? (fs::is_directory(fs::symlink_status(it->path(), e)) ? " (a folder)" : " (not a plain file)")
              : has_manifest ? " (not in its run's list)"
                             : "";
      }
    }
    if (ec) throw std::invalid_argument("--out: cannot read the folder " + quoted(out_dir) + " (" + ec.message() + ")");
    if (!foreign.empty() || (!has_manifest && !has_report && !fs::is_empty(folder, ec))) {
      if (foreign.empty()) foreign = "its files", why = " (no report.json or compare.json among them)";
      else foreign = "'" + foreign + "'";
      throw std::invalid_argument("--out: the folder " + quoted(out_dir) + " holds " + foreign + why +
                                  ", which no run of wmr-tuner wrote; a run replaces its output folder whole, so move "
                                  "that away or name another folder");
    }
  }
  // The nearest folder that exists must take new entries: the staging folder goes beside ours.
  fs::path ancestor = folder.parent_path();
  while (!fs::exists(fs::symlink_status(ancestor, ec)) && ancestor.has_relative_path()) ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor, ec))
    throw std::invalid_argument("--out: cannot create the folder " + quoted(out_dir) + " (" + quoted(ancestor) +
                                " is a file)");
  if (::access(ancestor.c_str(), W_OK | X_OK) != 0)
    throw std::invalid_argument("--out: cannot write in " + quoted(ancestor) + " (" + systemReason(errno) + ")");
  return folder;
}

void writeOutputFolder(const fs::path& out_dir, const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path folder = checkOutputFolder(out_dir);
  std::set<std::string> names;
  for (const auto& [name, content] : files)
    if (name.empty() || name == "." || name == ".." || name == kRunManifestName || name.find('/') != std::string::npos ||
        !names.insert(name).second)
      throw std::invalid_argument("--out: '" + name + "' is no file name of its own for a run's folder");

  // The missing ancestors, created now and removed again if the write fails.
  const fs::path parent = folder.parent_path();
  fs::path first_created;
  for (fs::path p = parent; !fs::exists(p) && p.has_relative_path(); p = p.parent_path()) first_created = p;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("--out: cannot create the folder " + quoted(parent) + " (" + ec.message() + ")");
  removeStaleSiblings(folder);

  const fs::path staging = stagingSibling(folder, "new", ::getpid());
  const auto undo = [&] {
    if (fs::exists(staging)) removeGuarded(staging);
    if (!first_created.empty())
      for (fs::path p = parent; within(p, first_created); p = p.parent_path()) {
        std::error_code e;
        if (!fs::remove(p, e)) break;  // not empty, or gone
      }
  };
  try {
    {
      Guard guard;
      fs::remove_all(staging, ec);  // a killed run of an earlier process with our PID
      if (!fs::create_directory(staging, ec) || ec)
        throw std::runtime_error("--out: cannot create " + quoted(staging) + " (" + ec.message() + ")");
      addTemporary(staging);
    }
    std::string manifest = "wmr-tuner run: the files of one run, written and replaced whole\n";
    for (const auto& [name, content] : files) {
      writeStagedFile(staging / name, folder / name, content);
      manifest += name + '\n';
    }
    writeStagedFile(staging / kRunManifestName, folder / kRunManifestName, manifest);
    syncFolder(staging);

    bool exchanged = false;
    {
      Guard guard;
      if (!fs::exists(fs::symlink_status(folder, ec))) {
        if (::rename(staging.c_str(), folder.c_str()) != 0)
          throw std::runtime_error("--out: cannot create the folder " + quoted(folder) + " (" + systemReason(errno) + ")");
        dropTemporary(staging);
      } else if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE) == 0) {
        exchanged = true;  // the staging name now holds the earlier set, still a temporary
      } else if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
        throw std::runtime_error("--out: cannot replace the folder " + quoted(folder) + " (" + systemReason(errno) + ")");
      }
    }
    if (!exchanged && fs::exists(staging)) {
      // A file system without an atomic exchange: two renames, the folder absent between them
      // (a kill in that instant leaves the earlier set under the ".wmr-old-" name beside it).
      const fs::path old = stagingSibling(folder, "old", ::getpid());
      {
        Guard guard;
        fs::remove_all(old, ec);
        if (::rename(folder.c_str(), old.c_str()) != 0)
          throw std::runtime_error("--out: cannot replace the folder " + quoted(folder) + " (" + systemReason(errno) + ")");
        addTemporary(old);
        if (::rename(staging.c_str(), folder.c_str()) != 0) {
          const int error = errno;
          if (::rename(old.c_str(), folder.c_str()) == 0) dropTemporary(old);
          throw std::runtime_error("--out: cannot replace the folder " + quoted(folder) + " (" + systemReason(error) + ")");
        }
        dropTemporary(staging);
      }
      syncFolder(parent);
      removeGuarded(old);
      return;
    }
    syncFolder(parent);
    if (exchanged) removeGuarded(staging);
  } catch (...) {
    try {
      undo();
    } catch (...) {
    }
    throw;
  }
}

void abandonOutputWrites() noexcept {
  try {
    std::lock_guard<std::mutex> lock(writes().mutex);
    writes().abandoned = true;
    for (const fs::path& p : writes().temporaries) {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
    writes().temporaries.clear();
  } catch (...) {
  }
}

}  // namespace wmr
