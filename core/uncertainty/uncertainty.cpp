#include "uncertainty/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <set>

#include <boost/math/special_functions/erf.hpp>
#include <boost/random/sobol.hpp>

#include "common/random.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {

// The streams of counterWord() each use of randomness draws from (docs/model.md §11); the plant's
// own noise streams are 1 … 15, under a sample's own seed.
constexpr std::uint64_t kShiftStream = 0x5000;       // + dimension: Sobol's shift
constexpr std::uint64_t kPermutationStream = 0x6000;  // + dimension: LHS's pairing
constexpr std::uint64_t kJitterStream = 0x7000;       // + dimension: LHS's place in a stratum
constexpr std::uint64_t kRandomStream = 0x8000;       // + dimension: plain random values
constexpr std::uint64_t kNoiseSeedStream = 0x9000;    // a sample's plant seed

/// Φ(z), the standard normal CDF.
double normalCdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }
/// Φ⁻¹(p) for p ∈ (0, 1).
double normalQuantile(double p) {
  p = std::clamp(p, std::numeric_limits<double>::min(), 1.0 - 0x1.0p-53);
  return -std::numbers::sqrt2 * boost::math::erfc_inv(2.0 * p);
}

/// Q(z) = 1 − Φ(z), accurate far above the mean.
double upperTail(double z) { return 0.5 * std::erfc(z / std::numbers::sqrt2); }
/// Q⁻¹(q) for q ∈ (0, 1).
double upperTailQuantile(double q) {
  q = std::clamp(q, std::numeric_limits<double>::min(), 1.0 - 0x1.0p-53);
  return std::numbers::sqrt2 * boost::math::erfc_inv(2.0 * q);
}

/// Into the open interval (0, 1), where every inverse CDF is finite.
double open(double u) { return std::clamp(u, 0x1.0p-54, 1.0 - 0x1.0p-53); }

}  // namespace

void Distribution::validate(const std::string& path) const {
  switch (kind) {
    case Kind::Uniform:
      if (!lower || !upper) throwInvalid(path, "a uniform range [lower, upper]", "no range");
      requireFinite(path + ".uniform lower", *lower);
      requireFinite(path + ".uniform upper", *upper);
      if (!(*lower < *upper)) throwInvalid(path + ".uniform", "lower < upper", formatNumber(*lower) + ", " + formatNumber(*upper));
      return;
    case Kind::Relative:
      requireNonNegative(path + ".relative", fraction);
      return;
    case Kind::Normal:
      requirePositive(path + ".normal", sigma);
      if (mean) requireFinite(path + ".mean", *mean);
      if (lower) requireFinite(path + ".lower", *lower);
      if (upper) requireFinite(path + ".upper", *upper);
      if (lower && upper && !(*lower < *upper))
        throwInvalid(path, "lower < upper", formatNumber(*lower) + ", " + formatNumber(*upper));
      return;
  }
}

double Distribution::valueAt(double u, double nominal) const {
  u = open(u);
  switch (kind) {
    case Kind::Uniform:
      return *lower + u * (*upper - *lower);
    case Kind::Relative:
      return nominal * (1.0 + fraction * (2.0 * u - 1.0));
    case Kind::Normal: {
      const double m = mean.value_or(nominal);
      // Truncation by inverse transform: the quantile u of the normal restricted to [lower, upper]
      // is Φ⁻¹(Φ(α) + u (Φ(β) − Φ(α))), α and β the bounds in standard units.
      // Above the mean the upper-tail probabilities Q(z) = 1 − Φ(z) are the accurate ones (Φ
      // rounds to 1 from about 8σ on): there the same quantile is Q⁻¹(Q(α) − u (Q(α) − Q(β))).
      const double za = lower ? (*lower - m) / sigma : -HUGE_VAL;
      const double zb = upper ? (*upper - m) / sigma : HUGE_VAL;
      double value;
      if (za > 0.0) {
        const double qa = upperTail(za), qb = upper ? upperTail(zb) : 0.0;
        value = m + sigma * upperTailQuantile(qa - u * (qa - qb));
      } else {
        const double pa = lower ? normalCdf(za) : 0.0;
        const double pb = upper ? normalCdf(zb) : 1.0;
        value = m + sigma * normalQuantile(pa + u * (pb - pa));
      }
      if (lower) value = std::max(value, *lower);  // rounding in a far tail
      if (upper) value = std::min(value, *upper);
      return value;
    }
  }
  return nominal;
}

std::string_view samplingName(SamplingMethod method) {
  switch (method) {
    case SamplingMethod::Sobol: return "sobol";
    case SamplingMethod::LatinHypercube: return "lhs";
    case SamplingMethod::Random: return "random";
  }
  return "sobol";
}

SamplingMethod parseSamplingMethod(std::string_view name, std::string_view field) {
  for (const SamplingMethod m : {SamplingMethod::Sobol, SamplingMethod::LatinHypercube, SamplingMethod::Random})
    if (samplingName(m) == name) return m;
  throwInvalid(field, "sobol, lhs or random", "'" + std::string(name) + "'");
}

void UncertaintySettings::validate() const {
  if (parameters.empty()) throwInvalid("uncertainty.parameters", "at least one uncertain setting", "none");
  if (parameters.size() > kMaxUncertainParameters)
    throwInvalid("uncertainty.parameters", "at most " + std::to_string(kMaxUncertainParameters) + " settings",
                 std::to_string(parameters.size()));
  std::set<std::string> keys;
  for (const UncertainParameter& p : parameters) {
    const std::string path = "uncertainty.parameters." + p.key;
    if (p.key.empty()) throwInvalid("uncertainty.parameters key", "a scenario key such as robot.mass_kg", "\"\"");
    if (!keys.insert(p.key).second) throwInvalid(path, "one distribution per key", "a second one");
    p.distribution.validate(path);
  }
  if (samples < 1 || samples > kMaxSamples)
    throwInvalid("uncertainty.samples", "a whole number 1 … " + std::to_string(kMaxSamples), std::to_string(samples));
  if (!(static_cast<double>(seed) < kMaxSeed))
    throwInvalid("uncertainty.seed", "a whole number below 2^53", std::to_string(seed));
}

std::vector<std::vector<double>> unitSamples(SamplingMethod method, std::size_t dimension, std::size_t count,
                                             std::uint64_t seed) {
  std::vector<std::vector<double>> points(count, std::vector<double>(dimension));
  if (dimension == 0 || count == 0) return points;
  switch (method) {
    case SamplingMethod::Sobol: {
      // Sobol's points with Joe and Kuo's direction numbers (Boost.Random), each dimension shifted
      // modulo 1 by a seeded amount (a Cranley-Patterson rotation): the low discrepancy stays, the
      // first point is not the corner, and seeds give independent randomised sets.
      boost::random::sobol engine(dimension);
      std::vector<double> shift(dimension);
      for (std::size_t j = 0; j < dimension; ++j) shift[j] = unitOpen(counterWord(seed, kShiftStream + j, 0));
      // Boost's engine starts after the sequence's first point, the origin; it is put back, so
      // that the first 2^m points are a (t, m, d)-net (each axis: one point per 1/2^m).
      for (std::size_t i = 0; i < count; ++i)
        for (std::size_t j = 0; j < dimension; ++j) {
          const double u = (i == 0 ? 0.0 : static_cast<double>(engine() >> 11) * 0x1.0p-53) + shift[j];
          points[i][j] = open(u >= 1.0 ? u - 1.0 : u);
        }
      return points;
    }
    case SamplingMethod::LatinHypercube: {
      const double n = static_cast<double>(count);
      std::vector<std::size_t> stratum(count);
      for (std::size_t j = 0; j < dimension; ++j) {
        std::iota(stratum.begin(), stratum.end(), std::size_t{0});
        for (std::size_t k = count - 1; k > 0; --k) {  // Fisher-Yates, from a counter-based stream
          const double u = unitOpen(counterWord(seed, kPermutationStream + j, k));
          std::swap(stratum[k], stratum[std::min(k, static_cast<std::size_t>(u * static_cast<double>(k + 1)))]);
        }
        for (std::size_t i = 0; i < count; ++i)
          points[i][j] =
              open((static_cast<double>(stratum[i]) + unitOpen(counterWord(seed, kJitterStream + j, i))) / n);
      }
      return points;
    }
    case SamplingMethod::Random:
      for (std::size_t i = 0; i < count; ++i)
        for (std::size_t j = 0; j < dimension; ++j) points[i][j] = unitOpen(counterWord(seed, kRandomStream + j, i));
      return points;
  }
  return points;
}

std::uint64_t sampleNoiseSeed(std::uint64_t seed, std::size_t sample) {
  return counterWord(seed, kNoiseSeedStream, sample) >> 11;  // below 2^53, as plant.seed must be
}

}  // namespace wmr
