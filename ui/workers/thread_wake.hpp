#pragma once
// A wake-up that a worker thread sends to the thread owning this object (the GUI thread) without
// calling into Qt: post() adds to an eventfd counter, and a QSocketNotifier on the owner's event
// loop reads it and emits woken(). Posts made before the owner runs coalesce into one woken().
//
// Why not QMetaObject::invokeMethod: a queued call allocates its event on the worker thread and
// runs and frees it on the GUI thread, ordered only by Qt 5's own futex-based mutexes, which
// ThreadSanitizer cannot see — every hand-over was reported as a race (tests/tsan/README.md).
// With this, the worker thread never enters Qt; the data it hands over goes into a mailbox under
// a std::mutex that the receiver takes when woken, an ordering TSan checks.

#include <QObject>

class QSocketNotifier;

namespace wmr::ui {

class ThreadWake : public QObject {
  Q_OBJECT

 public:
  /// On the thread that is to be woken. Throws std::system_error if no eventfd can be made.
  explicit ThreadWake(QObject* parent = nullptr);
  ~ThreadWake() override;
  ThreadWake(const ThreadWake&) = delete;
  ThreadWake& operator=(const ThreadWake&) = delete;

  /// From any thread; never blocks, never fails (the counter saturates at 2^64 - 2 posts).
  void post() const;

 Q_SIGNALS:
  /// On the owner's thread, once for one or more posts since the last woken().
  void woken();

 private:
  void drain();

  int fd_ = -1;
  QSocketNotifier* notifier_ = nullptr;
};

}  // namespace wmr::ui
