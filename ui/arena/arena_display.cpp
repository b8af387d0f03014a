#include "arena/arena_display.hpp"

#include <algorithm>

namespace wmr::ui {

void ArenaDisplay::setRun(std::shared_ptr<const RunLog> log, const RobotParams& robot) {
  log_ = std::move(log);
  robot_ = robot;
  k_ = log_ && !log_->samples.empty() ? log_->samples.size() - 1 : 0;
  if (log_) fitted_ = ArenaView::fitting(*log_, 0, 0);
  redraw();
}

void ArenaDisplay::setSampleIndex(std::size_t k) {
  k_ = k;
  redraw();
}

ArenaFrame ArenaDisplay::frame(int width_px, int height_px) const {
  if (log_ == nullptr || log_->samples.empty()) return arenaFrame(log_.get(), k_, robot_, width_px, height_px);
  ArenaFrame out{fitted_, {}};
  out.view.width_px = width_px;
  out.view.height_px = height_px;
  out.triangles = buildArena(*log_, std::min(k_, log_->samples.size() - 1), robot_, out.view);
  return out;
}

}  // namespace wmr::ui
