#pragma once
// QwtSeriesData adapters: the plots read a run's log in place, with no copy per curve.

#include <memory>

#include <QPointF>
#include <QRectF>
#include <qwt_series_data.h>

#include "sim/run_log.hpp"

namespace wmr::ui {

/// A value of one sample, e.g. its time or its x error.
using SampleValue = double (*)(const Sample&);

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
