#pragma once
// Monte Carlo evaluation (docs/model.md §11): one gain set on every robot of a population, in
// parallel, and what a user reads from it: the distribution of each score, the divergence rate,
// and per-time bands (p5, median, p95) of the logged signals. Deterministic at any thread count:
// sample i's run depends on sample i alone, and its results go to slot i.

#include <array>
#include <cstddef>
#include <optional>
#include <stop_token>
#include <string_view>
#include <vector>

#include "control/controller_params.hpp"
#include "sim/run_log.hpp"
#include "sim/simulator.hpp"
#include "study/population.hpp"

namespace wmr {

/// The signals a band is drawn for: the pose, the world-frame position errors x_r − x and y_r − y
/// and e3 (what the error figures show), the velocities and the torques.
enum class BandSignal : std::size_t { X, Y, Theta, ErrorX, ErrorY, E3, V, Omega, TauR, TauL };
inline constexpr std::size_t kBandSignalCount = 10;
inline constexpr std::array<std::string_view, kBandSignalCount> kBandSignalNames = {
    "x", "y", "theta", "error_x", "error_y", "e3", "v", "omega", "tau_r", "tau_l"};
double bandValue(const Sample& s, BandSignal signal);

/// Per band time: the 5th, 50th and 95th percentiles over the runs that have not diverged by then.
struct Band {
  std::vector<double> t;
  std::array<std::vector<double>, kBandSignalCount> p5, median, p95;
  std::vector<std::size_t> alive;  ///< runs that reached this time
  bool empty() const { return t.empty(); }
  const std::vector<double>& low(BandSignal s) const { return p5[static_cast<std::size_t>(s)]; }
  const std::vector<double>& mid(BandSignal s) const { return median[static_cast<std::size_t>(s)]; }
  const std::vector<double>& high(BandSignal s) const { return p95[static_cast<std::size_t>(s)]; }
};

/// The distribution of one score over the runs that did not diverge.
struct ScoreDistribution {
  double mean = 0.0, median = 0.0, p5 = 0.0, p95 = 0.0, worst = 0.0;  ///< worst: the largest
};
/// Of `values` (unsorted, not empty): the percentiles by linear interpolation between order
/// statistics (Hyndman and Fan's type 7, as NumPy's default).
ScoreDistribution distributionOf(std::vector<double> values);
/// The q-quantile (0 ≤ q ≤ 1) of sorted values by the same rule.
double sortedQuantile(const std::vector<double>& sorted, double q);
/// The same of unsorted values, by selection (reorders them).
double selectedQuantile(std::vector<double>& values, double q);

struct MonteCarloOptions {
  std::size_t threads = 0;    ///< 0: every core
  bool band = true;           ///< compute the bands (keeps each run's band signals while it runs)
  std::size_t kept_runs = 0;  ///< keep the logs of the first this many samples (faint curves)
  /// The band holds every sample time unless N × times × signals exceeds this many values; then
  /// every k-th time (k the least that fits), so memory stays bounded. The kept runs are cut to
  /// as many whole logs as fit in as many values. Each thread holds one run's log while it runs.
  std::size_t max_band_values = 32'000'000;  // 256 MB
};

struct MonteCarloResult {
  std::vector<std::string> keys;            ///< the population's
  std::vector<std::vector<double>> values;  ///< per sample
  std::vector<RunSummary> runs;             ///< per sample
  std::size_t diverged = 0;
  bool cancelled = false;  ///< a stop request cut it short: nothing in it is to be shown
  /// Over the runs that did not diverge; nullopt when all did.
  std::optional<ScoreDistribution> mse_x, mse_y, mse_theta, itae, saturation;
  Band band;
  std::vector<RunLog> kept;  ///< the first kept_runs samples' logs

  std::size_t size() const { return runs.size(); }
  double divergenceRate() const { return runs.empty() ? 0.0 : static_cast<double>(diverged) / static_cast<double>(runs.size()); }
  /// The first `most` diverged samples' indices.
  std::vector<std::size_t> divergedSamples(std::size_t most) const;
};

/// Simulates `params` on every scenario of the population.
MonteCarloResult runMonteCarlo(const Population& population, const ControllerParams& params,
                               const MonteCarloOptions& options = {}, std::stop_token stop = {});

}  // namespace wmr
