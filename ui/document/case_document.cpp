#include "document/case_document.hpp"

#include <stdexcept>

#include <QUndoStack>

#include "common/value_check.hpp"
#include "document/edit_history.hpp"
#include "io/uncertainty_io.hpp"
#include "scenario/parameter_paths.hpp"

namespace wmr::ui {

namespace {

/// The tunable parameters (the gains, λ, μ) that differ, by their names.
std::vector<std::size_t> changedTunables(const Scenario& before, const Scenario& after) {
  const ControllerParams a = before.params(), b = after.params();
  std::vector<std::size_t> changed;
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i)
    if (a.get(i) != b.get(i)) changed.push_back(i);
  return changed;
}

/// "k1 0.3 → 0.34", "3 settings", or empty when no tunable parameter changed.
std::string tunableChange(const Scenario& before, const Scenario& after) {
  const std::vector<std::size_t> changed = changedTunables(before, after);
  if (changed.empty()) return {};
  // A gain by its name, as the Gains dock labels it; λ and μ by their file keys.
  const auto name = [](std::size_t i) {
    return i < Gains::kCount ? std::string(kParameters[i].name) : "controller.fractional." + std::string(kParameters[i].name);
  };
  if (changed.size() > 1) {
    std::string names;
    for (std::size_t k = 0; k < changed.size() && k < 4; ++k) names += (k == 0 ? "" : ", ") + name(changed[k]);
    return std::to_string(changed.size()) + " settings: " + names + (changed.size() > 4 ? ", …" : "");
  }
  const std::size_t i = changed.front();
  return name(i) + " " + formatSignificant(before.params().get(i)) + " → " + formatSignificant(after.params().get(i));
}

}  // namespace

CaseDocument::CaseDocument(QObject* parent)
    : QObject(parent), history_(new EditHistory(
                           [this](const Scenario& state) {
                             edited_ = state;
                             Q_EMIT restored();
                           },
                           this)) {}

CaseDocument::~CaseDocument() = default;

void CaseDocument::load(const Scenario& scenario, std::string case_name) {
  loaded_ = edited_ = scenario;
  case_name_ = std::move(case_name);
  history_->reset(edited_);
}

QString CaseDocument::title() const {
  return case_name_.empty() ? "file: " + QString::fromStdString(loaded_.name) : QString::fromStdString(case_name_);
}

void CaseDocument::finishEdit(const std::string& action, const EditHistory::Change& change) {
  history_->record(edited_, action, change);
  Q_EMIT changed();
}

void CaseDocument::setTunable(const ControllerParams& params, const std::string& action) {
  if (history_->restoring()) return;  // a panel echoing the state being restored: it is that state
  edited_.setTunable(params);
  // Told and merged by the parameters that changed since the last step (a drag on k1 is one step).
  std::string keys;
  for (const std::size_t i : changedTunables(history_->state(), edited_)) keys += std::string(kParameters[i].name) + ";";
  finishEdit(action, {keys, tunableChange});
}

void CaseDocument::setControllerAndGains(std::shared_ptr<const ControllerType> controller, const ControllerParams& params,
                                         const std::string& action) {
  if (history_->restoring()) return;
  edited_.controller = std::move(controller);
  edited_.setTunable(params);
  finishEdit(action);
}

void CaseDocument::setPlant(const PlantSettings& plant, const std::string& action) {
  if (history_->restoring()) return;
  edited_.plant = plant;
  finishEdit(action);
}

void CaseDocument::setUncertainty(std::optional<UncertaintySettings> uncertainty, const std::string& action) {
  if (history_->restoring()) return;
  if (uncertainty) {
    uncertainty->validate();
    checkUncertainKeys(edited_, *uncertainty);
  }
  edited_.uncertainty = std::move(uncertainty);
  finishEdit(action);
}

void CaseDocument::setParameter(std::string_view key, double value, const std::string& action) {
  if (history_->restoring()) return;
  const std::optional<ScenarioParameter> parameter = findParameter(edited_, key);
  if (!parameter) throw std::invalid_argument(std::string(key) + ": no such number in this case");
  if (!parameter->info.range.contains(value))
    throw std::invalid_argument(std::string(key) + ": " + formatSignificant(value) + " is not " + parameter->info.range.text());
  setPresent(*parameter, value, action);
}

bool CaseDocument::setNumber(std::string_view key, double value, const std::string& action) {
  if (history_->restoring()) return true;  // the state being restored: it has the number
  const std::optional<ScenarioParameter> parameter = findParameter(edited_, key);
  if (!parameter) return false;
  setPresent(*parameter, value, action);
  return true;
}

void CaseDocument::setPresent(const ScenarioParameter& p, double value, const std::string& action) {
  if (p.get(edited_) == value) return;  // nothing changes (a plant robot is not made for it)
  p.set(edited_, value);
  finishEdit(action, {p.info.key, [p](const Scenario& before, const Scenario& after) -> std::string {
                        const std::optional<double> a = p.get(before), b = p.get(after);
                        if (a == b) return {};
                        const auto text = [](const std::optional<double>& v) { return v ? formatSignificant(*v) : "none"; };
                        return p.info.key + " " + text(a) + " → " + text(b);
                      }});
}

std::shared_ptr<const Trajectory> CaseDocument::setPoints(std::vector<PathPoint> points, const std::string& action,
                                                          bool finished) {
  if (history_->restoring()) return nullptr;
  // Whether the case runs points other than the last step's (a drag's moves before this one).
  const bool moved = edited_.trajectory.points != history_->state().trajectory.points;
  edited_.trajectory.points = std::move(points);
  if (!finished) {
    Q_EMIT changed();  // the history takes the drag once it is finished
    return nullptr;
  }
  std::shared_ptr<const Trajectory> made;
  try {
    made = edited_.trajectory.shared();
  } catch (const std::invalid_argument&) {
    // Back to the points of the last step recorded: those of before the drag.
    edited_.trajectory.points = history_->state().trajectory.points;
    if (moved) Q_EMIT changed();  // the run on screen is of a drag's move: back to the last step's
    throw;
  }
  finishEdit(action);
  return made;
}

void CaseDocument::edit(const std::function<void(Scenario&)>& change, const std::string& action) {
  if (history_->restoring()) return;
  change(edited_);
  finishEdit(action);
}

QUndoStack* CaseDocument::undoStack() const { return history_->stack(); }

bool CaseDocument::undo() {
  if (!history_->stack()->canUndo()) return false;
  history_->stack()->undo();
  return true;
}

bool CaseDocument::redo() {
  if (!history_->stack()->canRedo()) return false;
  history_->stack()->redo();
  return true;
}

}  // namespace wmr::ui
