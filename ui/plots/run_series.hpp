#pragma once
// QwtSeriesData adapters: the plots read a run's log in place, with no copy per curve.

#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <QPointF>
#include <QRectF>
#include <qwt_scale_map.h>
#include <qwt_series_data.h>

#include "sim/run_log.hpp"

namespace wmr::ui {

/// A value of one sample, e.g. its time or its x error.
using SampleValue = double (*)(const Sample&);

/// The values the figures plot, one definition each.
namespace sample_value {
inline double time(const Sample& s) { return s.t; }
inline double x(const Sample& s) { return s.x; }
inline double y(const Sample& s) { return s.y; }
inline double xRef(const Sample& s) { return s.x_r; }
inline double yRef(const Sample& s) { return s.y_r; }
inline double errorX(const Sample& s) { return s.x_r - s.x; }
inline double errorY(const Sample& s) { return s.y_r - s.y; }
inline double distance(const Sample& s) { return std::hypot(s.x_r - s.x, s.y_r - s.y); }
inline double errorTheta(const Sample& s) { return s.e3; }
inline double v(const Sample& s) { return s.v; }
inline double vCmd(const Sample& s) { return s.v_c; }
inline double omega(const Sample& s) { return s.omega; }
inline double omegaCmd(const Sample& s) { return s.omega_c; }
inline double tauR(const Sample& s) { return s.tau_r; }
inline double tauL(const Sample& s) { return s.tau_l; }
inline double lyapunov(const Sample& s) { return s.lyapunov; }
inline double xMeasured(const Sample& s) { return s.x_meas; }
inline double yMeasured(const Sample& s) { return s.y_meas; }
inline double tauRCommanded(const Sample& s) { return s.tau_r_cmd; }
inline double tauLCommanded(const Sample& s) { return s.tau_l_cmd; }
}  // namespace sample_value

/// Every value the figures plot of one run, each as a contiguous column with its range, taken in
/// one pass over the log. A log of 62 832 samples is 12.6 MB of 200-byte rows; a plot reading one
/// value per row would pull a cache line per sample for each of its curves, twice (its range, then
/// its drawing). The columns are made once per run and shared by every figure.
///
/// They lie in one block, each starting 64 bytes further into a 4 KiB page than the one before.
/// Columns of their own allocation (for a long run, each mapped pages of its own, all starting at
/// the same offset in a page) put the 19 values of a row at the same offset in 19 pages, in one
/// set of the L1 cache, which evicted them on every row: the pass took 5 ms at 62 833 samples,
/// 3.4 ms in one block (tests/benchmarks/README.md).
class RunColumns {
 public:
  explicit RunColumns(const RunLog& log);
  /// The column of `value` (size() values), or nullptr for a value this table does not hold.
  const double* column(SampleValue value) const;
  std::size_t size() const { return size_; }
  /// The lowest and highest value of a column (both 0 for an empty run).
  std::pair<double, double> range(SampleValue value) const;

  /// The columns of `log`, made on first use; the last few runs' are kept (GUI thread only).
  static std::shared_ptr<const RunColumns> of(const std::shared_ptr<const RunLog>& log);

 private:
  struct Column {
    SampleValue value;
    const double* data;
    double low = 0.0, high = 0.0;
  };
  const Column* find(SampleValue value) const;
  std::size_t size_ = 0;
  std::unique_ptr<double[]> block_;  ///< every column, not zeroed before its one write
  std::vector<Column> columns_;
};

/// One curve of a run: x and y of every sample, read from the run's columns (or from the log in
/// place, for a log that has none, as a sampled robot's kept path).
///
/// A curve over time can be drawn decimated: between beginView() and endView() (what
/// DecimatedCurve does around each paint) the series holds, per pixel column of the plot, the
/// first, the lowest, the highest and the last sample of that column, in time order, and one
/// sample beyond each end of the visible interval. Every peak stays (min/max decimation) and the
/// drawing costs a few points per column, whatever the run's length. A run with at most
/// kPointsPerColumn samples per column, or a curve not over time (the trajectory), is drawn
/// whole; a path (the trajectory) drops the samples less than half a pixel from the last one
/// kept. Outside a view, size() and sample() are every sample.
class RunSeries final : public QwtSeriesData<QPointF> {
 public:
  static constexpr std::size_t kPointsPerColumn = 4;

  RunSeries(std::shared_ptr<const RunLog> log, SampleValue x, SampleValue y);
  /// The same from the run's columns (RunColumns::of(log)), when they hold x and y.
  RunSeries(std::shared_ptr<const RunColumns> columns, std::shared_ptr<const RunLog> log, SampleValue x, SampleValue y);
  size_t size() const override;
  QPointF sample(size_t i) const override;
  QRectF boundingRect() const override;

  /// Decimates for the plot's maps (kept until a map or the log changes): a curve over time per
  /// pixel column of the visible interval, a path by dropping samples less than half a pixel
  /// from the last one kept.
  void beginView(const QwtScaleMap& x_map, const QwtScaleMap& y_map) const;
  void endView() const { viewing_ = false; }
  /// The sample indices of the current view, in order; empty: the whole run.
  const std::vector<std::uint32_t>& viewIndices() const { return kept_; }

 private:
  void computeBounds();  ///< from the log, read through x_ and y_
  double xAt(std::size_t i) const { return xs_ ? xs_[i] : x_(log_->samples[i]); }
  double yAt(std::size_t i) const { return ys_ ? ys_[i] : y_(log_->samples[i]); }

  std::shared_ptr<const RunLog> log_;
  std::shared_ptr<const RunColumns> columns_;
  const double* xs_ = nullptr;  ///< in columns_, or null: read the log
  const double* ys_ = nullptr;
  SampleValue x_, y_;
  QRectF bounds_;
  // The decimated view (GUI thread only, as every Qwt item).
  mutable bool viewing_ = false;
  mutable std::vector<std::uint32_t> kept_;
  struct ViewKey {
    double xs1 = 0, xs2 = 0, xp1 = 0, xp2 = 0, ys1 = 0, ys2 = 0, yp1 = 0, yp2 = 0;
    bool operator==(const ViewKey&) const = default;
  };
  void decimateColumns(double x0, double x1, int columns) const;
  void decimatePath(const QwtScaleMap& x_map, const QwtScaleMap& y_map) const;
  mutable ViewKey view_key_{0, 0, 0, -1, 0, 0, 0, -1};  ///< no view yet
};

}  // namespace wmr::ui
