#pragma once
// The optimisers a tuning request may name, one entry each: name, one-line description, its
// options (what --optimizer-option, the window and the files offer), its budget, and a factory from
// the request (and the start point, placed into the first population when the request asks for
// it). A new optimiser is its class in optim/ plus one entry in optimisers(). makeOptimiser() adds
// the request's polish (optim/polish.hpp) on a share of the same budget.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "optim/option_spec.hpp"
#include "optim/optimiser.hpp"
#include "tuning/tuning_request.hpp"

namespace wmr {

struct OptimiserType {
  std::string name;
  std::string description;
  /// Its options as request.optimiser_options holds them; empty for pso, whose options are the
  /// request's `pso` fields.
  std::vector<OptionSpec> options;
  /// The simulations the request plans in all (a polish's included).
  std::function<std::size_t(const TuningRequest&)> evaluations;
  /// The optimiser for at most `cap` simulations (≤ evaluations(request); less when a polish takes
  /// its share).
  std::function<std::unique_ptr<Optimiser>(const TuningRequest& request, const Point& start, std::size_t cap)> make;
  /// The request's options in words, for report.md ("preset paper, 50 particles × 50 iterations,
  /// c1 = 1, …").
  std::function<std::string(const TuningRequest&)> settings;
  /// Its budget in a few words, for compare.md ("paper 50 × 50").
  std::function<std::string(const TuningRequest&)> budget;
  /// The simulations of one generation (what a polish reports at a time).
  std::function<std::size_t(const TuningRequest&)> generation_size;
  /// Its options are the request's `pso` fields (preset, particles, iterations, c1, …) rather than
  /// `options`: the PSO flags, the dock's swarm boxes and the report's options are its.
  bool uses_pso_options = false;
  /// As figures title it ("PSO convergence"); empty: the name.
  std::string title;
  /// What its generation is called in figures ("swarm", "population").
  std::string members_word = "population";
  const std::string& shownTitle() const { return title.empty() ? name : title; }
};

/// Every optimiser, the default first; immutable.
const std::vector<OptimiserType>& optimisers();
/// By name; throws std::invalid_argument "FIELD: expected one of …, got 'NAME'".
const OptimiserType& optimiserNamed(std::string_view name, std::string_view field);

/// Throws std::invalid_argument naming the option ("optimiser_options.sigma0: …", "polish_share: …")
/// for options the request's optimiser does not have or that are out of range.
void validateOptimiserChoice(const TuningRequest& request);
/// The request's optimiser, followed by its polish when one is asked for: the global stage keeps
/// budget − polish share, the polish has the rest, and the total is evaluations(request).
std::unique_ptr<Optimiser> makeOptimiser(const TuningRequest& request, const Point& start);
/// "pso paper", "cmaes + bobyqa (20 %)": the method in a few words, for tables.
std::string methodText(const TuningRequest& request);
/// The optimiser's settings (OptimiserType::settings) and the polish's, for report.md.
std::string settingsText(const TuningRequest& request);
/// The budget in a few words (OptimiserType::budget, and the polish's share), for compare.md.
std::string budgetText(const TuningRequest& request);
/// Every option of the request's optimiser with its value (defaults filled in); empty for pso.
OptionValues resolvedOptions(const TuningRequest& request);

}  // namespace wmr
