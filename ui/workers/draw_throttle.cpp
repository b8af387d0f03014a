#include "workers/draw_throttle.hpp"

namespace wmr::ui {

DrawThrottle::DrawThrottle(int interval_ms, std::function<void()> draw, QObject* parent)
    : QObject(parent), interval_ms_(interval_ms), draw_(std::move(draw)) {
  timer_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, &DrawThrottle::draw);
}

void DrawThrottle::request() {
  if (timer_.isActive()) return;  // a draw is due; it takes the newest state
  const qint64 since = last_.isValid() ? last_.elapsed() : interval_ms_;
  if (since >= interval_ms_)
    draw();
  else
    timer_.start(static_cast<int>(interval_ms_ - since));
}

void DrawThrottle::flush() {
  timer_.stop();
  draw();
}

void DrawThrottle::draw() {
  last_.start();
  draw_();
}

}  // namespace wmr::ui
