#pragma once
// Fractional calculus for the FOPID of docs/model.md §6: Grünwald-Letnikov with a finite memory,
//   D^α f(t_k) ≈ T0^(−α) Σ_{j=0}^{min(k, m−1)} w_j f(t_(k−j)),  w_0 = 1,  w_j = w_(j−1) (1 − (α + 1)/j),
// α > 0 a derivative, α < 0 an integral (D^(−λ)); history before t = 0 is zero.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace wmr {

/// The FOPID's fractional orders and its memory length, with the paper's PID (λ = μ = 1) and
/// a memory of 1000 samples (100 s at T0 = 0.1 s: every paper case whole) as defaults.
struct FractionalParams {
  double lambda = 1.0;        ///< integral order λ in (0, 2) (kParameters' "lambda")
  double mu = 1.0;            ///< derivative order μ in (0, 2) (kParameters' "mu")
  std::size_t memory = 1000;  ///< samples of history in the sums, 1 … kMaxMemory
  static constexpr std::size_t kMaxMemory = 1000000;
  /// A memory length read as a number (from a file): a whole number of samples in 1 … kMaxMemory,
  /// else std::invalid_argument naming `field`.
  static std::size_t memoryFrom(double samples, std::string_view field);
  static std::string memoryExpected();  ///< "a whole number of samples from 1 to 1000000"
  /// Throws std::invalid_argument naming "<prefix>.lambda" etc.
  void validate(std::string_view prefix = "controller.fractional") const;
  bool operator==(const FractionalParams&) const = default;
};

/// The first `count` Grünwald-Letnikov weights of order α (computed once per controller).
std::vector<double> grunwaldLetnikovWeights(double alpha, std::size_t count);

}  // namespace wmr
