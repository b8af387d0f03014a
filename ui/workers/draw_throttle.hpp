#pragma once
// Batches redraws of a view fed faster than it is worth drawing (PlotJuggler's way): request()
// draws at once when the last draw is at least `interval` ago, and otherwise once when it is due,
// with whatever is newest then. Lives on the GUI thread.

#include <functional>

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace wmr::ui {

class DrawThrottle : public QObject {
 public:
  DrawThrottle(int interval_ms, std::function<void()> draw, QObject* parent = nullptr);
  void request();
  /// Draws now and drops a pending draw (the last one of a run).
  void flush();
  /// Forgets the last draw: the next request draws at once.
  void reset() { last_.invalidate(); }

 private:
  void draw();
  int interval_ms_;
  std::function<void()> draw_;
  QTimer timer_;
  QElapsedTimer last_;
};

}  // namespace wmr::ui
