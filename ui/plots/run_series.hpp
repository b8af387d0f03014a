#pragma once
// QwtSeriesData adapters: the plots read a run's log in place, with no copy per curve.

#include <cmath>
#include <memory>

#include <QPointF>
#include <QRectF>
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

class RunSeries final : public QwtSeriesData<QPointF> {
 public:
  RunSeries(std::shared_ptr<const RunLog> log, SampleValue x, SampleValue y);
  size_t size() const override;
  QPointF sample(size_t i) const override;
  QRectF boundingRect() const override;

 private:
  std::shared_ptr<const RunLog> log_;
  SampleValue x_, y_;
  QRectF bounds_;
};

}  // namespace wmr::ui
