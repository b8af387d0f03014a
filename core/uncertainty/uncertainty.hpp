#pragma once
// Uncertainty on a scenario's numbers (docs/model.md §11): which settings are not known exactly,
// each with a distribution, and how a population of sampled robots is drawn from them. The
// settings are plain data checked on their own here; that a key names a number of the scenario,
// and that every sample is a valid scenario, is checked where samples are applied (study/).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace wmr {

/// One setting's distribution. Relative and Normal without a mean are centred on the setting's
/// nominal value (the scenario's own).
struct Distribution {
  enum class Kind {
    Uniform,   ///< uniform on [lower, upper]
    Relative,  ///< uniform on nominal · [1 − fraction, 1 + fraction]
    Normal,    ///< N(mean, sigma²), truncated to [lower, upper] where those are given
  };
  Kind kind = Kind::Relative;
  double fraction = 0.0;            ///< Relative: ≥ 0
  double sigma = 0.0;               ///< Normal: > 0
  std::optional<double> mean;       ///< Normal: default the nominal value
  std::optional<double> lower, upper;  ///< Uniform: both; Normal: either, or none (truncation)

  /// Throws std::invalid_argument naming `path` (e.g. "uncertainty.parameters.robot.mass_kg").
  void validate(const std::string& path) const;
  /// The value at the quantile u ∈ (0, 1) (the inverse CDF), for a setting whose nominal value is
  /// `nominal`. Monotone in u; within [lower, upper] where those bound it.
  double valueAt(double u, double nominal) const;
  bool operator==(const Distribution&) const = default;
};

struct UncertainParameter {
  std::string key;  ///< a scenario key path, e.g. "plant.robot.mass_kg"
  Distribution distribution;
  bool operator==(const UncertainParameter&) const = default;
};

enum class SamplingMethod {
  Sobol,           ///< Sobol points (Boost.Random), shifted modulo 1 by the seed
  LatinHypercube,  ///< one point in each of N strata per dimension, strata paired at random
  Random,          ///< independent uniform values
};
std::string_view samplingName(SamplingMethod method);  ///< "sobol", "lhs", "random"
/// Throws std::invalid_argument "FIELD: expected sobol, lhs or random, got 'NAME'".
SamplingMethod parseSamplingMethod(std::string_view name, std::string_view field);

inline constexpr std::size_t kMaxUncertainParameters = 64;
inline constexpr std::size_t kMaxSamples = 100'000;

/// scenario.uncertainty.
struct UncertaintySettings {
  std::vector<UncertainParameter> parameters;  ///< the dimensions of the sampling, in this order
  std::size_t samples = 64;                    ///< the population's size (window and --monte-carlo default)
  std::uint64_t seed = 1;
  SamplingMethod sampling = SamplingMethod::Sobol;

  /// Names "uncertainty.…": 1 … kMaxUncertainParameters parameters with distinct keys, samples
  /// 1 … kMaxSamples, seed < 2^53, each distribution valid.
  void validate() const;
  bool operator==(const UncertaintySettings&) const = default;
};

/// `count` points of the unit cube (0, 1)^dimension, row i the i-th sample: the same (method,
/// dimension, count, seed) gives the same points on every machine.
std::vector<std::vector<double>> unitSamples(SamplingMethod method, std::size_t dimension, std::size_t count,
                                             std::uint64_t seed);

/// The seed of sample i's own random streams (its plant noise), independent of every other
/// sample's and of the sampling's own streams.
std::uint64_t sampleNoiseSeed(std::uint64_t seed, std::size_t sample);

}  // namespace wmr
