#include "study/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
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

double selectedQuantile(std::vector<double>& values, double q) {
  WMR_DEMAND(!values.empty());
  const double h = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(lo);
  std::nth_element(values.begin(), at, values.end());
  const double low = *at;
  if (lo + 1 >= values.size()) return low;
  const double high = *std::min_element(at + 1, values.end());  // the next order statistic
  return low + (h - static_cast<double>(lo)) * (high - low);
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
    while (stride < times && n * ((times + stride - 1) / stride) * kBandSignalCount > options.max_band_values) ++stride;
  const std::size_t band_times = options.band ? (times + stride - 1) / stride : 0;
  // [sample][signal][time]: each run writes its own contiguous block; a diverged run's block ends
  // at its length (the times after it are not read).
  const std::size_t block = kBandSignalCount * band_times;
  std::unique_ptr<double[]> values(options.band ? new double[n * block] : nullptr);
  std::vector<std::size_t> lengths(n, 0);
  // Kept logs are whole runs: as many as fit in max_band_values doubles too.
  const std::size_t per_log = times * sizeof(Sample) / sizeof(double);
  const std::size_t kept = std::min({options.kept_runs, n, options.max_band_values / std::max<std::size_t>(per_log, 1)});
  result.kept.resize(kept);

  parallelFor(n, options.threads, [&](std::size_t i) {
    if (stop.stop_requested()) return;
    const CaseAssembly assembly(population.scenarios[i]);
    RunLog log;  // freed after each run: a thread holds at most one run's log
    result.runs[i] = assembly.run(params, options.band || i < kept ? &log : nullptr, stop);
    if (options.band) {
      double* mine = &values[i * block];
      std::size_t k = 0;
      for (; k < band_times && k * stride < log.samples.size(); ++k)
        for (std::size_t s = 0; s < kBandSignalCount; ++s)
          mine[s * band_times + k] = bandValue(log.samples[k * stride], static_cast<BandSignal>(s));
      lengths[i] = k;
    }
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
    // Per time and signal, three order statistics by selection (not a sort): O(N) each. The
    // times are independent, so they are shared out among the threads too.
    Band& band = result.band;
    std::vector<std::size_t> alive(band_times, 0);
    for (std::size_t s = 0; s < kBandSignalCount; ++s) {
      band.p5[s].assign(band_times, 0.0);
      band.median[s].assign(band_times, 0.0);
      band.p95[s].assign(band_times, 0.0);
    }
    // Times in tiles of 8 (one cache line of each run's row), so the gather reads whole lines.
    constexpr std::size_t kTile = 8;
    const std::size_t tiles = (band_times + kTile - 1) / kTile;
    parallelFor(tiles, options.threads, [&](std::size_t tile) {
      const std::size_t k0 = tile * kTile, k1 = std::min(band_times, k0 + kTile);
      std::array<std::vector<double>, kTile> columns;
      for (auto& c : columns) c.reserve(n);
      for (std::size_t s = 0; s < kBandSignalCount; ++s) {
        for (auto& c : columns) c.clear();
        for (std::size_t i = 0; i < n; ++i) {
          const double* row = &values[i * block + s * band_times];
          for (std::size_t k = k0; k < std::min(k1, lengths[i]); ++k) columns[k - k0].push_back(row[k]);
        }
        for (std::size_t k = k0; k < k1; ++k) {
          std::vector<double>& column = columns[k - k0];
          alive[k] = column.size();
          if (column.empty()) continue;
          band.p5[s][k] = selectedQuantile(column, 0.05);
          band.median[s][k] = selectedQuantile(column, 0.5);
          band.p95[s][k] = selectedQuantile(column, 0.95);
        }
      }
    });
    // The band ends where every run had diverged.
    std::size_t end = 0;
    while (end < band_times && alive[end] > 0) ++end;
    for (std::size_t k = 0; k < end; ++k) band.t.push_back(static_cast<double>(k * stride) * sim.sample_period_s);
    band.alive.assign(alive.begin(), alive.begin() + static_cast<std::ptrdiff_t>(end));
    for (std::size_t s = 0; s < kBandSignalCount; ++s) {
      band.p5[s].resize(end);
      band.median[s].resize(end);
      band.p95[s].resize(end);
    }
  }
  return result;
}

}  // namespace wmr
