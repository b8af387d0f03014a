#pragma once
// The controller comparison in the form of the paper's Table 3: per case and channel x, y, θ the
// MSE of each controller, and the improvement of the first controller over each other one,
// (MSE_other − MSE_first) / MSE_other in %, positive when the first is better.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/report_io.hpp"

namespace wmr {

struct ComparisonCase {
  std::string name;
  std::vector<CaseResult> runs;  ///< one per controller, the first being the one compared
};

nlohmann::json comparisonJson(const std::vector<ComparisonCase>& cases, const std::string& version);
std::string comparisonMarkdown(const std::vector<ComparisonCase>& cases, const std::string& version,
                               const std::vector<std::vector<std::string>>& figures);
/// One row per case, channel and controller: case,channel,controller,status,mse,improvement_of_first_pct,…
std::string comparisonCsv(const std::vector<ComparisonCase>& cases, const std::string& version);

}  // namespace wmr
