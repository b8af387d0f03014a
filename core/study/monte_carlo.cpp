#include "study/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "common/demand.hpp"
#include "optim/parallel_for.hpp"
#include "scenario/case_run.hpp"

namespace wmr {

double bandValue(const Sample& s, BandSignal signal) {
  switch (signal) {
    case BandSignal::X: return s.x;
    case BandSignal::Y: return s.y;
    case BandSignal::Theta: return s.theta;
    case BandSignal::ErrorX: return s.x_r - s.x;
    case BandSignal::ErrorY: return s.y_r - s.y;
    case BandSignal::E3: return s.e3;
    case BandSignal::V: return s.v;
    case BandSignal::Omega: return s.omega;
    case BandSignal::TauR: return s.tau_r;
    case BandSignal::TauL: return s.tau_l;
  }
  return 0.0;
}

double sortedQuantile(const std::vector<double>& sorted, double q) {
  WMR_DEMAND(!sorted.empty());
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

ScoreDistribution distributionOf(std::vector<double> values) {
  WMR_DEMAND(!values.empty());
  std::sort(values.begin(), values.end());
  ScoreDistribution d;
  d.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  d.median = sortedQuantile(values, 0.5);
  d.p5 = sortedQuantile(values, 0.05);
  d.p95 = sortedQuantile(values, 0.95);
  d.worst = values.back();
  return d;
}

std::vector<std::size_t> MonteCarloResult::divergedSamples(std::size_t most) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < runs.size() && out.size() < most; ++i)
    if (runs[i].status != RunStatus::Ok) out.push_back(i);
  return out;
}

MonteCarloResult runMonteCarlo(const Population& population, const ControllerParams& params,
                               const MonteCarloOptions& options, std::stop_token stop) {
  MonteCarloResult result;
  result.keys = population.keys;
  result.values = population.values;
  const std::size_t n = population.size();
  result.runs.resize(n);
  if (n == 0) return result;

  // Every sample shares the nominal timing (the timing is never sampled), so the band's times are
  // the first sample's.
  const SimulationSettings& sim = population.scenarios.front().simulation;
  const std::size_t times = sim.sampleCount() + 1;
  std::size_t stride = 1;
  if (options.band)
    while (n * ((times + stride - 1) / stride) * kBandSignalCount > options.max_band_values) ++stride;
  const std::size_t band_times = options.band ? (times + stride - 1) / stride : 0;
  // [signal][time][sample], NaN where the run had ended (diverged) before that time.
  std::vector<double> values(options.band ? kBandSignalCount * band_times * n : 0,
                            std::numeric_limits<double>::quiet_NaN());
  const std::size_t kept = std::min(options.kept_runs, n);
  result.kept.resize(kept);

  parallelFor(n, options.threads, [&](std::size_t i) {
    if (stop.stop_requested()) return;
    const CaseAssembly assembly(population.scenarios[i]);
    RunLog log;
    result.runs[i] = assembly.run(params, options.band || i < kept ? &log : nullptr, stop);
    if (options.band)
      for (std::size_t k = 0; k < band_times && k * stride < log.samples.size(); ++k)
        for (std::size_t s = 0; s < kBandSignalCount; ++s)
          values[(s * band_times + k) * n + i] =
              bandValue(log.samples[k * stride], static_cast<BandSignal>(s));
    if (i < kept) result.kept[i] = std::move(log);
  });
  result.cancelled = stop.stop_requested() ||
                     std::any_of(result.runs.begin(), result.runs.end(), [](const RunSummary& r) { return r.cancelled; });
  if (result.cancelled) return result;

  std::vector<double> mx, my, mt, itae, sat;
  for (const RunSummary& r : result.runs) {
    if (r.status != RunStatus::Ok) {
      ++result.diverged;
      continue;
    }
    mx.push_back(r.metrics.mse_x);
    my.push_back(r.metrics.mse_y);
    mt.push_back(r.metrics.mse_theta);
    itae.push_back(r.metrics.itae);
    sat.push_back(r.saturationFraction());
  }
  if (!mx.empty()) {
    result.mse_x = distributionOf(std::move(mx));
    result.mse_y = distributionOf(std::move(my));
    result.mse_theta = distributionOf(std::move(mt));
    result.itae = distributionOf(std::move(itae));
    result.saturation = distributionOf(std::move(sat));
  }

  if (options.band) {
    Band& band = result.band;
    std::vector<double> column;
    column.reserve(n);
    for (std::size_t k = 0; k < band_times; ++k) {
      band.t.push_back(static_cast<double>(k * stride) * sim.sample_period_s);
      std::size_t alive = 0;
      for (std::size_t s = 0; s < kBandSignalCount; ++s) {
        column.clear();
        const double* row = &values[(s * band_times + k) * n];
        for (std::size_t i = 0; i < n; ++i)
          if (!std::isnan(row[i])) column.push_back(row[i]);
        alive = column.size();
        if (column.empty()) break;
        std::sort(column.begin(), column.end());
        band.p5[s].push_back(sortedQuantile(column, 0.05));
        band.median[s].push_back(sortedQuantile(column, 0.5));
        band.p95[s].push_back(sortedQuantile(column, 0.95));
      }
      if (alive == 0) {  // every run had diverged: the band ends here
        band.t.pop_back();
        break;
      }
      band.alive.push_back(alive);
    }
  }
  return result;
}

}  // namespace wmr
