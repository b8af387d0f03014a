#include "document/recovery_file.hpp"

#include <QStandardPaths>
#include <QString>

#include "common/demand.hpp"
#include "io/atomic_file.hpp"
#include "io/json_reader.hpp"

namespace wmr::ui {

std::filesystem::path RecoveryFile::standardPath() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return std::filesystem::path(dir.toStdString()) / "recovery-session.json";
}

RecoveryFile::RecoveryFile(std::filesystem::path file)
    : file_(std::move(file)), thread_([this](std::stop_token stop) { run(std::move(stop)); }) {}

RecoveryFile::~RecoveryFile() {
  flush();
  thread_.request_stop();
  wake_.notify_all();
}

void RecoveryFile::post(const Session& session) {
  std::string text = sessionToJson(session).dump(2) + "\n";
  {
    const std::lock_guard lock(mutex_);
    pending_ = std::move(text);
  }
  wake_.notify_all();
}

void RecoveryFile::remove() {
  {
    std::unique_lock lock(mutex_);
    pending_.reset();
    idle_.wait(lock, [this] { return !writing_; });  // a write in flight must not land after the removal
  }
  std::error_code ec;
  std::filesystem::remove(file_, ec);
}

bool RecoveryFile::exists() const {
  std::error_code ec;
  return std::filesystem::is_regular_file(file_, ec);
}

std::optional<Session> RecoveryFile::load(const Registry& registry, std::string* error) const {
  if (!exists()) return std::nullopt;
  try {
    return loadSessionFile(file_, registry);
  } catch (const std::exception& e) {
    if (error) *error = failureText(e);
    return std::nullopt;
  }
}

void RecoveryFile::flush() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !pending_ && !writing_; });
}

void RecoveryFile::run(std::stop_token stop) {
  while (true) {
    std::string text;
    {
      std::unique_lock lock(mutex_);
      if (!wake_.wait(lock, stop, [this] { return pending_.has_value(); })) return;
      text = std::move(*pending_);
      pending_.reset();
      writing_ = true;
    }
    try {
      std::error_code ec;
      std::filesystem::create_directories(file_.parent_path(), ec);
      writeFileAtomic(file_, text);
    } catch (const std::exception&) {
      // A recovery file that cannot be written costs only the recovery; the work itself goes on.
    }
    {
      const std::lock_guard lock(mutex_);
      writing_ = false;
    }
    idle_.notify_all();
  }
}

}  // namespace wmr::ui
