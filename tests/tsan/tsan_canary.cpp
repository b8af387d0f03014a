// Shows that the ThreadSanitizer step can fail, and why the workers hand over as they do.
//   tsan_canary plain-race     two threads write one int unguarded: TSan must report it
//   tsan_canary queued-lambda  a worker thread fills a vector and hands it to the GUI thread in a
//                              lambda posted by QMetaObject::invokeMethod (the workers' old way):
//                              Qt 5 orders that by mutexes TSan cannot see, so it is reported
//   tsan_canary thread-wake    the same hand-over through a mailbox under a std::mutex and a
//                              ThreadWake (the workers' way now): no report
// In the old way TSan's verdict depended on timing: a GUI thread asleep in poll() reads the event
// dispatcher's wake-up descriptor, which TSan counts as an ordering, and one that is busy does
// not. The canary makes it deterministic: the GUI thread waits on a relaxed atomic (no ordering)
// and then runs the posted events directly. Each mode prints what it handed over.

#include <cstdio>
#include <atomic>
#include <cstring>
#include <memory>
#include <mutex>
#include <numeric>
#include <thread>
#include <vector>

#include <QCoreApplication>
#include <QMetaObject>

#include "workers/thread_wake.hpp"

namespace {

int plainRace() {
  int shared = 0;
  std::thread other([&] { shared += 1; });
  shared += 2;
  other.join();
  std::printf("sum %d\n", shared);
  return 0;
}

std::vector<int> work() {
  std::vector<int> v(1000);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

void waitRelaxed(const std::atomic<bool>& flag) {
  while (!flag.load(std::memory_order_relaxed)) std::this_thread::yield();
}

int queuedLambda() {
  long sum = 0;
  QObject receiver;
  std::atomic<bool> posted{false};
  std::thread worker([&] {
    auto data = std::make_shared<const std::vector<int>>(work());
    QMetaObject::invokeMethod(
        &receiver, [&sum, data] { sum = std::accumulate(data->begin(), data->end(), 0L); }, Qt::QueuedConnection);
    posted.store(true, std::memory_order_relaxed);
  });
  waitRelaxed(posted);
  QCoreApplication::sendPostedEvents();
  std::printf("sum %ld\n", sum);
  worker.join();
  return 0;
}

int threadWake() {
  long sum = 0;
  std::mutex mutex;
  std::shared_ptr<const std::vector<int>> mailbox;
  wmr::ui::ThreadWake wake;
  QObject::connect(&wake, &wmr::ui::ThreadWake::woken, [&] {
    std::shared_ptr<const std::vector<int>> data;
    {
      const std::lock_guard lock(mutex);
      data.swap(mailbox);
    }
    if (data) sum = std::accumulate(data->begin(), data->end(), 0L);
  });
  std::atomic<bool> posted{false};
  std::thread worker([&] {
    auto data = std::make_shared<const std::vector<int>>(work());
    {
      const std::lock_guard lock(mutex);
      mailbox = std::move(data);
    }
    wake.post();
    posted.store(true, std::memory_order_relaxed);
  });
  waitRelaxed(posted);
  while (sum == 0) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 100);
  std::printf("sum %ld\n", sum);
  worker.join();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: tsan_canary plain-race|queued-lambda|thread-wake\n");
    return 2;
  }
  if (std::strcmp(argv[1], "plain-race") == 0) return plainRace();
  QCoreApplication app(argc, argv);
  if (std::strcmp(argv[1], "queued-lambda") == 0) return queuedLambda();
  if (std::strcmp(argv[1], "thread-wake") == 0) return threadWake();
  std::fprintf(stderr, "tsan_canary: unknown mode '%s'\n", argv[1]);
  return 2;
}
