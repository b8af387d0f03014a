#include "workers/thread_wake.hpp"

#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <system_error>

#include <QSocketNotifier>

namespace wmr::ui {

ThreadWake::ThreadWake(QObject* parent) : QObject(parent) {
  fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "cannot make an eventfd for the worker threads");
  notifier_ = new QSocketNotifier(fd_, QSocketNotifier::Read, this);
  connect(notifier_, &QSocketNotifier::activated, this, &ThreadWake::drain);
}

ThreadWake::~ThreadWake() {
  delete notifier_;  // before the descriptor it watches is closed
  ::close(fd_);
}

void ThreadWake::post() const {
  const std::uint64_t one = 1;
  // Non-blocking: a full counter (EAGAIN) already means "woken pending", which is all a post says.
  [[maybe_unused]] const ssize_t written = ::write(fd_, &one, sizeof one);
}

void ThreadWake::drain() {
  std::uint64_t count = 0;
  if (::read(fd_, &count, sizeof count) != static_cast<ssize_t>(sizeof count)) return;  // nothing posted (EAGAIN)
  Q_EMIT woken();
}

}  // namespace wmr::ui
