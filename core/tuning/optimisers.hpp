#pragma once
// The optimisers a tuning request may name, one entry each: name, one-line description and a
// factory from the request (and the start point, placed into the first population when the
// request asks for it). A new optimiser is its class in optim/ plus one entry in optimisers().

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "optim/optimiser.hpp"
#include "tuning/tuning_request.hpp"

namespace wmr {

struct OptimiserType {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Optimiser>(const TuningRequest& request, const Point& start)> make;
  /// The request's options in words, for report.md ("preset paper, 50 particles × 50 iterations,
  /// c1 = 1, …").
  std::function<std::string(const TuningRequest&)> settings;
  /// Its budget in a few words, for compare.md ("paper 50 × 50").
  std::function<std::string(const TuningRequest&)> budget;
};

/// Every optimiser, the default first; immutable.
const std::vector<OptimiserType>& optimisers();
/// By name; throws std::invalid_argument "FIELD: expected one of …, got 'NAME'".
const OptimiserType& optimiserNamed(std::string_view name, std::string_view field);

}  // namespace wmr
