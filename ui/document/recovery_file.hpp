#pragma once
// No lost work: while the window has unsaved changes, the session is written to a recovery file
// (atomically, on a thread of its own, at most every few seconds), so that the next start after a
// crash or a kill can offer it back. A clean exit, or saving the session, removes it.
//
// Where: QStandardPaths::AppDataLocation/recovery-session.json (on Linux
// $XDG_DATA_HOME/wmr-tuner/recovery-session.json, by default ~/.local/share/wmr-tuner/).

#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "io/session_io.hpp"

namespace wmr::ui {

class RecoveryFile {
 public:
  /// The file at its standard place (the folder is made when first written).
  static std::filesystem::path standardPath();

  explicit RecoveryFile(std::filesystem::path file = standardPath());
  ~RecoveryFile();  ///< writes what is pending, then stops its thread
  RecoveryFile(const RecoveryFile&) = delete;
  RecoveryFile& operator=(const RecoveryFile&) = delete;

  /// Hands the session's text to the writer thread; a newer text replaces one not yet written.
  void post(const Session& session);
  /// Removes the file (and drops a pending write): nothing unsaved any more.
  void remove();
  /// The session a previous run left, if its file is there and reads; a file that does not read
  /// is reported in `error` and left for the user to look at.
  std::optional<Session> load(const Registry& registry, std::string* error = nullptr) const;
  bool exists() const;
  /// Blocks until every posted text is on disk (tests).
  void flush();
  const std::filesystem::path& path() const { return file_; }

 private:
  void run(std::stop_token stop);

  std::filesystem::path file_;
  mutable std::mutex mutex_;
  std::condition_variable_any wake_;
  std::condition_variable idle_;
  std::optional<std::string> pending_;
  bool writing_ = false;
  std::jthread thread_;  // last: stops and joins before the members it uses go
};

}  // namespace wmr::ui
