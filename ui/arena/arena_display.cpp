#include "arena/arena_display.hpp"

namespace wmr::ui {

void ArenaDisplay::setRun(std::shared_ptr<const RunLog> log, const RobotParams& robot) {
  log_ = std::move(log);
  robot_ = robot;
  k_ = log_ && !log_->samples.empty() ? log_->samples.size() - 1 : 0;
  redraw();
}

void ArenaDisplay::setSampleIndex(std::size_t k) {
  k_ = k;
  redraw();
}

ArenaFrame ArenaDisplay::frame(int width_px, int height_px) const {
  return arenaFrame(log_.get(), k_, robot_, width_px, height_px);
}

}  // namespace wmr::ui
