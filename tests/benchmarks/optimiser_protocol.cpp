// The optimiser protocol of tests/benchmarks/README.md: each method tunes each case from its
// scenario's gains with the ITAE objective, the protocol's bounds and the same budget, for seeds
// first … first + N − 1 (1 … 10 by default); a method's score is the median of the final ITAE values, with min and max beside it.
//
//   build/tests/benchmarks/wmr_optimiser_protocol [--cases circle-1,infinity-1,line-2] [--seeds 10] [--first-seed 1]
//       [--budget 2500] [--threads 0] [--runs] METHOD...
//
// A METHOD is NAME[:KEY=VALUE,...][+POLISH[:SHARE]], NAME a registered optimiser: "pso" (its KEYs:
// preset, particles, ring (neighbours a side), clamp), "cmaes:sigma0=0.3", "de:variant=1", "cmaes+bobyqa:0.2". The
// budget sets pso's iterations (budget / particles) and the others' evaluations. The Markdown
// table goes to standard output; --runs also prints every run's ITAE.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/value_check.hpp"
#include "control/parameters.hpp"
#include "io/scenario_io.hpp"
#include "tuning/optimisers.hpp"
#include "tuning/tuning_problem.hpp"
#include "tuning/tuning_run.hpp"

namespace {

using namespace wmr;

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

double number(const std::string& text, const std::string& field) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throwInvalid(field, "a number", "'" + text + "'");
  return v;
}

// The protocol's request for one method: bounds, objective, budget.
TuningRequest methodRequest(const std::string& method, std::size_t budget, std::size_t threads) {
  TuningRequest r;
  const std::vector<std::string> stages = split(method, '+');
  if (stages.empty() || stages.size() > 2) throwInvalid("method", "NAME[:OPTIONS][+POLISH[:SHARE]]", "'" + method + "'");
  const std::vector<std::string> head = split(stages[0], ':');
  r.optimiser = optimiserNamed(head.at(0), "method").name;
  r.pso.particles = 50;
  if (head.size() > 1)
    for (const std::string& kv : split(head[1], ',')) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throwInvalid("method " + method, "KEY=VALUE", "'" + kv + "'");
      const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
      if (r.optimiser == "pso" && key == "preset") {
        const std::size_t particles = r.pso.particles;
        r.preset = parsePreset(value, "preset");
        r.pso = PsoOptions::preset(r.preset);
        r.pso.particles = particles;
      } else if (r.optimiser == "pso" && key == "particles") {
        r.pso.particles = static_cast<std::size_t>(number(value, key));
      } else if (r.optimiser == "pso" && key == "ring") {  // ring topology with this many neighbours a side
        r.pso.topology = Topology::Ring;
        r.pso.ring_neighbours = static_cast<std::size_t>(number(value, key));
      } else if (r.optimiser == "pso" && key == "clamp") {
        r.pso.velocity_clamp = number(value, key);
      } else if (r.optimiser == "pso") {
        throwInvalid("method " + method, "pso keys preset, particles, ring or clamp", "'" + key + "'");
      } else {
        r.optimiser_options[key] = number(value, key);
      }
    }
  if (r.optimiser == "pso") {
    r.pso.iterations = budget / r.pso.particles;
  } else {
    r.optimiser_options["evaluations"] = static_cast<double>(budget);
  }
  r.pso.threads = threads;
  if (stages.size() == 2) {
    const std::vector<std::string> polish = split(stages[1], ':');
    r.polish.method = polishMethodNamed(polish.at(0), "polish").name;
    if (polish.size() > 1) r.polish.share = number(polish[1], "polish share");
    if (polish.size() > 2) r.polish.initial_step = number(polish[2], "polish step");
  }
  // The protocol's bounds (the issue's): the rest of the table's defaults are not tuned here.
  const std::vector<std::pair<const char*, std::pair<double, double>>> bounds = {
      {"Kp", {0.01, 5}}, {"Ki", {0, 2}},       {"Kd", {0, 0.5}},  {"k1", {0.01, 10}},
      {"k2", {0.01, 50}}, {"k3", {0.01, 20}}, {"k4", {0.01, 20}}};
  for (const auto& [name, range] : bounds) {
    const std::size_t i = *parameterIndex(name);
    r.tuning.bounds.lower[i] = range.first;
    r.tuning.bounds.upper[i] = range.second;
  }
  r.tuning.objective = "itae";
  validateOptimiserChoice(r);
  return r;
}

struct Runs {
  std::vector<double> itae, seconds;
  std::size_t evaluations = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : v[n / 2 - 1];  // the protocol's: the 5th best of 10
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> cases = {"circle-1", "infinity-1", "line-2"}, methods;
  std::size_t seeds = 10, first_seed = 1, budget = 2500, threads = 0;
  bool print_runs = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const auto next = [&]() -> std::string {
        if (i + 1 >= argc) throwInvalid(a, "a value", "nothing");
        return argv[++i];
      };
      if (a == "--cases") cases = split(next(), ',');
      else if (a == "--seeds") seeds = static_cast<std::size_t>(number(next(), a));
      else if (a == "--first-seed") first_seed = static_cast<std::size_t>(number(next(), a));
      else if (a == "--budget") budget = static_cast<std::size_t>(number(next(), a));
      else if (a == "--threads") threads = static_cast<std::size_t>(number(next(), a));
      else if (a == "--runs") print_runs = true;
      else if (a.rfind("--", 0) == 0) throwInvalid("arguments", "--cases, --seeds, --first-seed, --budget, --threads, --runs or a method", "'" + a + "'");
      else methods.push_back(a);
    }
    if (methods.empty()) methods = {"pso", "pso:preset=linear-inertia", "pso:preset=constriction", "cmaes", "de",
                                    "sade", "pagmo-pso", "pso:preset=linear-inertia,clamp=0.5+neldermead:0.3"};
    if (seeds < 1 || seeds > 1000) throwInvalid("--seeds", "1 to 1000", std::to_string(seeds));
    if (budget < 10) throwInvalid("--budget", "at least 10", std::to_string(budget));
    for (const std::string& m : methods) (void)methodRequest(m, budget, threads);
  } catch (const std::exception& e) {
    std::cerr << "wmr_optimiser_protocol: " << e.what() << "\n";
    return 2;
  }

  std::printf("| case | method | median ITAE | min | max | simulations | wall median [s] |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const std::string& name : cases) {
    const Scenario scenario = loadScenarioFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/" + name + ".json");
    for (const std::string& method : methods) {
      const TuningRequest base = methodRequest(method, budget, threads);
      Runs runs;
      for (std::size_t seed = first_seed; seed < first_seed + seeds; ++seed) {
        TuningRequest r = base;
        r.seed = seed;
        const auto t0 = std::chrono::steady_clock::now();
        const TuningRecord record = tuneGains({scenario}, r);
        runs.seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        runs.itae.push_back(record.result.best_fitness);
        runs.evaluations = std::max(runs.evaluations, record.result.evaluations);
        if (print_runs) {
          std::string gains;
          for (const std::size_t i : record.tuned)
            gains += " " + std::string(kParameters[i].name) + "=" + formatNumber(record.best.get(i));
          std::fprintf(stderr, "%s %s seed %zu: ITAE %s, %zu simulations, %.2f s,%s\n", name.c_str(), method.c_str(), seed,
                       fitnessText(record.result.best_fitness).c_str(), record.result.evaluations, runs.seconds.back(),
                       gains.c_str());
        }
      }
      const auto [lo, hi] = std::minmax_element(runs.itae.begin(), runs.itae.end());
      std::printf("| %s | %s | %s | %s | %s | %zu | %.2f |\n", name.c_str(), method.c_str(),
                  fitnessText(median(runs.itae)).c_str(), fitnessText(*lo).c_str(), fitnessText(*hi).c_str(),
                  runs.evaluations, median(runs.seconds));
      std::fflush(stdout);
    }
  }
  return 0;
}
