#include "plots/run_series.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <ranges>
#include <utility>

namespace wmr::ui {

namespace {
/// Every value the figures and the comparison plot (sample_value).
constexpr SampleValue kColumnValues[] = {
    sample_value::time,   sample_value::x,        sample_value::y,         sample_value::xRef,
    sample_value::yRef,   sample_value::errorX,   sample_value::errorY,
    sample_value::errorTheta, sample_value::v,    sample_value::vCmd,      sample_value::omega,
    sample_value::omegaCmd, sample_value::tauR,   sample_value::tauL,      sample_value::lyapunov,
    sample_value::xMeasured, sample_value::yMeasured, sample_value::tauRCommanded, sample_value::tauLCommanded};
}  // namespace

RunColumns::RunColumns(const RunLog& log) : size_(log.samples.size()) {
  constexpr std::size_t kCount = std::size(kColumnValues);
  constexpr std::size_t kPage = 4096 / sizeof(double), kLine = 64 / sizeof(double);
  // Column c starts at c × stride: a whole number of pages plus c cache lines (see the class).
  const std::size_t stride = (size_ + kPage - 1) / kPage * kPage + kLine;
  block_.reset(new double[kCount * stride]);
  columns_.reserve(kCount);
  for (std::size_t c = 0; c < kCount; ++c) columns_.push_back({kColumnValues[c], block_.get() + c * stride, 0.0, 0.0});
  if (size_ == 0) return;
  // One pass over the rows, each column written in order, with its range. The values are spelled
  // out here rather than called through kColumnValues' pointers (a call per value and row): the
  // same definitions, checked equal in tests/ui/plots (RunColumnsTest).
  double* out[kCount];
  double low[kCount], high[kCount];
  for (std::size_t c = 0; c < kCount; ++c) out[c] = block_.get() + c * stride;
  for (std::size_t i = 0; i < size_; ++i) {
    const Sample& s = log.samples[i];
    const double ex = s.x_r - s.x, ey = s.y_r - s.y;
    const double row[] = {s.t,     s.x,   s.y,       s.x_r,   s.y_r,   ex,      ey,        s.e3,        s.v,        s.v_c,
                          s.omega, s.omega_c, s.tau_r, s.tau_l, s.lyapunov, s.x_meas, s.y_meas, s.tau_r_cmd, s.tau_l_cmd};
    static_assert(std::size(row) == kCount);
    if (i == 0)
      for (std::size_t c = 0; c < kCount; ++c) low[c] = high[c] = row[c];
    for (std::size_t c = 0; c < kCount; ++c) {
      out[c][i] = row[c];
      // A NaN never wins a comparison here, except in row 0, where it starts both (the simulator
      // stops before it logs a value that is not finite).
      low[c] = row[c] < low[c] ? row[c] : low[c];
      high[c] = row[c] > high[c] ? row[c] : high[c];
    }
  }
  for (std::size_t c = 0; c < kCount; ++c) {
    columns_[c].low = low[c];
    columns_[c].high = high[c];
  }
}

const RunColumns::Column* RunColumns::find(SampleValue value) const {
  for (const Column& c : columns_)
    if (c.value == value) return &c;
  return nullptr;
}

const double* RunColumns::column(SampleValue value) const {
  const Column* c = find(value);
  return c ? c->data : nullptr;
}

std::pair<double, double> RunColumns::range(SampleValue value) const {
  const Column* c = find(value);
  return c ? std::pair{c->low, c->high} : std::pair{0.0, 0.0};
}

std::shared_ptr<const RunColumns> RunColumns::of(const std::shared_ptr<const RunLog>& log) {
  // The run on screen, the baseline, the All cases dock's six runs: a few entries are enough.
  struct Entry {
    std::weak_ptr<const RunLog> log;
    const RunLog* key;
    std::shared_ptr<const RunColumns> columns;
  };
  static std::vector<Entry> cache;
  constexpr std::size_t kKept = 10;  // the main run, the baseline, the six cases and a little more
  for (Entry& e : cache)
    if (e.key == log.get() && !e.log.expired() && !e.log.owner_before(log) && !log.owner_before(e.log)) return e.columns;
  auto columns = std::make_shared<const RunColumns>(*log);
  std::erase_if(cache, [](const Entry& e) { return e.log.expired(); });
  if (cache.size() >= kKept) cache.erase(cache.begin());
  cache.push_back({log, log.get(), columns});
  return columns;
}

RunSeries::RunSeries(std::shared_ptr<const RunColumns> columns, std::shared_ptr<const RunLog> log, SampleValue x, SampleValue y)
    : log_(std::move(log)), columns_(std::move(columns)), x_(x), y_(y) {
  xs_ = columns_->column(x);
  ys_ = columns_->column(y);
  if (xs_ == nullptr || ys_ == nullptr) {
    xs_ = ys_ = nullptr;  // a value the columns lack: read from the log
    computeBounds();
    return;
  }
  if (log_->samples.empty()) return;
  const auto [x0, x1] = columns_->range(x);
  const auto [y0, y1] = columns_->range(y);
  bounds_ = QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

RunSeries::RunSeries(std::shared_ptr<const RunLog> log, SampleValue x, SampleValue y)
    : log_(std::move(log)), x_(x), y_(y) {
  computeBounds();
}

void RunSeries::computeBounds() {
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

size_t RunSeries::size() const { return viewing_ && !kept_.empty() ? kept_.size() : log_->samples.size(); }

QPointF RunSeries::sample(size_t i) const {
  const std::size_t k = viewing_ && !kept_.empty() ? kept_[i] : i;
  return {xAt(k), yAt(k)};
}

void RunSeries::beginView(const QwtScaleMap& x_map, const QwtScaleMap& y_map) const {
  viewing_ = true;
  const ViewKey key{x_map.s1(), x_map.s2(), x_map.p1(), x_map.p2(), y_map.s1(), y_map.s2(), y_map.p1(), y_map.p2()};
  if (key == view_key_) return;  // the same view: kept
  view_key_ = key;
  kept_.clear();
  if (x_ == &sample_value::time)
    decimateColumns(x_map.s1(), x_map.s2(), static_cast<int>(std::ceil(std::abs(x_map.p2() - x_map.p1()))));
  else
    decimatePath(x_map, y_map);
}

void RunSeries::decimatePath(const QwtScaleMap& x_map, const QwtScaleMap& y_map) const {
  // A path (the trajectory): a sample less than half a pixel from the last one kept adds nothing
  // visible; the first and the last always stay.
  const std::size_t n = log_->samples.size();
  if (n <= 2) return;
  kept_.push_back(0);
  double px = x_map.transform(xAt(0)), py = y_map.transform(yAt(0));
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double qx = x_map.transform(xAt(i)), qy = y_map.transform(yAt(i));
    if (std::abs(qx - px) < 0.5 && std::abs(qy - py) < 0.5) continue;
    kept_.push_back(static_cast<std::uint32_t>(i));
    px = qx;
    py = qy;
  }
  kept_.push_back(static_cast<std::uint32_t>(n - 1));
  if (kept_.size() == n) kept_.clear();  // nothing dropped: whole
}

void RunSeries::decimateColumns(double x0, double x1, int columns) const {
  if (x0 > x1) std::swap(x0, x1);
  const std::vector<Sample>& samples = log_->samples;
  if (columns <= 0 || !(x1 > x0) || !std::isfinite(x1 - x0)) return;
  const auto first = std::lower_bound(samples.begin(), samples.end(), x0, [](const Sample& s, double t) { return s.t < t; });
  const auto last = std::upper_bound(samples.begin(), samples.end(), x1, [](double t, const Sample& s) { return t < s.t; });
  // One sample beyond each end, so that the line runs to the canvas's edges.
  const std::size_t begin = first == samples.begin() ? 0 : static_cast<std::size_t>(first - samples.begin()) - 1;
  const std::size_t end = last == samples.end() ? samples.size() : static_cast<std::size_t>(last - samples.begin()) + 1;
  if (end - begin <= kPointsPerColumn * static_cast<std::size_t>(columns)) return;  // few enough: whole
  const double per_column = static_cast<double>(columns) / (x1 - x0);
  kept_.reserve(kPointsPerColumn * static_cast<std::size_t>(columns) + 4);
  const auto push = [this](std::size_t i) {
    if (kept_.empty() || kept_.back() < i) kept_.push_back(static_cast<std::uint32_t>(i));
  };
  // The pixel column of sample i; it never decreases with i (the times rise, and a rounded
  // subtraction and product keep their order), so a column's samples are found by bisection.
  const auto column_of = [&](std::size_t i) { return std::floor((xAt(i) - x0) * per_column); };
  std::size_t i = begin;
  while (i < end) {
    // The samples of one pixel column: [i, j).
    const double column = column_of(i);
    const auto rest = std::views::iota(i + 1, end);  // the first index past the column is in [i + 1, end]
    const auto past = std::ranges::partition_point(rest, [&](std::size_t k) { return column_of(k) == column; });
    const std::size_t j = i + 1 + static_cast<std::size_t>(std::ranges::distance(rest.begin(), past));
    std::size_t low = i, high = i;
    // Reads the columns directly where there are some (the loop the compiler can keep tight).
    const auto extremes = [&](const auto& y_of) {
      double y_low = y_of(i), y_high = y_low;
      for (std::size_t k = i + 1; k < j; ++k) {
        // A NaN never wins a comparison: it is neither the low nor the high (the log has none).
        const double y = y_of(k);
        if (y < y_low) y_low = y, low = k;
        if (y > y_high) y_high = y, high = k;
      }
    };
    if (ys_ != nullptr)
      extremes([&](std::size_t k) { return ys_[k]; });
    else
      extremes([&](std::size_t k) { return yAt(k); });
    push(i);
    push(std::min(low, high));
    push(std::max(low, high));
    push(j - 1);
    i = j;
  }
}

QRectF RunSeries::boundingRect() const { return bounds_; }

}  // namespace wmr::ui
