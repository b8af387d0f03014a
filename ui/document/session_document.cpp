#include "document/session_document.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <QFileInfo>

namespace wmr::ui {

SessionDocument::SessionDocument(std::vector<Scenario> builtins) : builtins_(std::move(builtins)) {
  if (builtins_.empty()) throw std::invalid_argument("no built-in scenarios: the six paper cases are needed");
  case_.load(builtins_.front(), builtins_.front().name);
}

std::vector<std::string> SessionDocument::builtinNames() const {
  std::vector<std::string> names;
  for (const Scenario& s : builtins_) names.push_back(s.name);
  return names;
}

const Scenario* SessionDocument::builtin(const std::string& name) const {
  const auto it = std::find_if(builtins_.begin(), builtins_.end(), [&](const Scenario& s) { return s.name == name; });
  return it == builtins_.end() ? nullptr : &*it;
}

void SessionDocument::load(const Scenario& scenario, std::string case_name) {
  case_.load(scenario, std::move(case_name));
  edited_ = false;
}

void SessionDocument::markSaved(const QString& path) {
  path_ = path;
  modified_ = edited_ = false;
}

std::optional<QString> SessionDocument::overwriteQuestion(const QString& path, const Registry& registry) const {
  // The file as it is now: another window or program may have saved another case there.
  std::string held;
  try {
    held = loadSessionFile(std::filesystem::path(path.toStdString()), registry).scenario.name;
  } catch (const std::exception&) {
    if (!QFileInfo::exists(path)) return std::nullopt;  // gone: nothing to lose
    held.clear();
  }
  const std::string& current = case_.scenario().name;
  if (!held.empty() && held == current) return std::nullopt;
  return QString("%1 now holds %2, not %3. Replace it with this session?")
      .arg(QFileInfo(path).fileName(),
           held.empty() ? QString("something other than a session of this window")
                        : QString::fromStdString("the session of " + held),
           QString::fromStdString(current));
}

Session SessionDocument::session(const TuningRequest& request, const std::array<std::size_t, 2>& cloud) const {
  Session session;
  session.scenario = case_.scenario();
  if (baseline_) session.baseline = baseline_->scenario;
  session.tuning = request;
  session.cloud = cloud;
  return session;
}

CaseResult SessionDocument::reportCase() const {
  if (!result_) throw std::runtime_error("nothing to export yet: no run has finished");
  CaseResult c(*result_);
  if (tuning_ && c.scenario.params() == tuning_->best) c.tuning = tuning_;
  return c;
}

std::vector<Scenario> SessionDocument::tuningScenarios(const TuningRequest& request) const {
  const Scenario& current = case_.scenario();
  std::vector<Scenario> scenarios{current};
  for (const std::string& name : request.joint_with) {
    const Scenario* joint = builtin(name);
    if (joint == nullptr || name == current.name) continue;
    scenarios.push_back(joint->withTuningOf(current));
  }
  return scenarios;
}

std::string reportForExtension(const std::vector<CaseResult>& cases, const std::string& version, const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == "json") return reportJson(cases, version).dump(2) + "\n";
  if (suffix == "md") return reportMarkdown(cases, version, {});
  if (suffix == "csv") return reportCsv(cases, version);
  throw std::invalid_argument(path.toStdString() + ": unknown report format '." + suffix.toStdString() +
                              "' (use .json, .md or .csv)");
}

}  // namespace wmr::ui
