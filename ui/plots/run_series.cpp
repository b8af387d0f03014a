#include "plots/run_series.hpp"

#include <algorithm>

namespace wmr::ui {

RunSeries::RunSeries(std::shared_ptr<const RunLog> log, SampleValue x, SampleValue y)
    : log_(std::move(log)), x_(x), y_(y) {
  if (log_->samples.empty()) return;
  double x0 = x_(log_->samples.front()), x1 = x0, y0 = y_(log_->samples.front()), y1 = y0;
  for (const Sample& s : log_->samples) {
    x0 = std::min(x0, x_(s));
    x1 = std::max(x1, x_(s));
    y0 = std::min(y0, y_(s));
    y1 = std::max(y1, y_(s));
  }
  bounds_ = QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

size_t RunSeries::size() const { return log_->samples.size(); }

QPointF RunSeries::sample(size_t i) const {
  const Sample& s = log_->samples[i];
  return {x_(s), y_(s)};
}

QRectF RunSeries::boundingRect() const { return bounds_; }

}  // namespace wmr::ui
