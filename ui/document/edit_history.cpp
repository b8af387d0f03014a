#include "document/edit_history.hpp"

#include <algorithm>

#include <QDateTime>
#include <QUndoCommand>
#include <QUndoStack>

#include "common/value_check.hpp"
#include "io/scenario_io.hpp"

namespace wmr::ui {

namespace {

/// A JSON pointer as the scenario file's key: a gain by its name ("/controller/gains/k1" → "k1"), any other
/// setting by its dotted path ("/plant/robot/mass_kg" → "plant.robot.mass_kg": the plant's mass
/// is not the nominal robot's).
std::string leaf(const std::string& pointer) {
  if (const auto at = pointer.find("/gains/"); at != std::string::npos) return pointer.substr(at + 7);
  std::string key = pointer.substr(1);
  std::replace(key.begin(), key.end(), '/', '.');
  return key;
}

std::string valueText(const nlohmann::json& v) {
  if (v.is_number()) return formatSignificant(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "none";
  return v.dump();
}

}  // namespace

/// One change: the whole edited scenario before and after it.
class EditCommand : public QUndoCommand {
 public:
  EditCommand(EditHistory* history, Scenario before, Scenario after, const QString& text, QString keys,
              std::function<std::string(const Scenario&, const Scenario&)> describe)
      : QUndoCommand(text), history_(history), before_(std::move(before)), after_(std::move(after)),
        keys_(std::move(keys)), describe_(std::move(describe)), when_(QDateTime::currentMSecsSinceEpoch()) {}
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = static_cast<const EditCommand*>(other);
    if (keys_.isEmpty() || next->keys_ != keys_ || next->when_ - when_ > EditHistory::kMergeMs) return false;
    after_ = next->after_;
    when_ = next->when_;
    // The drag's whole change: from where it started to where it ended.
    const std::string text = describe_ ? describe_(before_, after_) : EditHistory::describe(before_, after_);
    setText(QString::fromStdString(text));
    if (text.empty()) setObsolete(true);  // dragged back to where it started
    return true;
  }
  void undo() override { history_->apply(before_); }
  void redo() override {
    if (first_) {
      first_ = false;  // pushed after the edit: the panels already hold it
      return;
    }
    history_->apply(after_);
  }

 private:
  EditHistory* history_;
  Scenario before_, after_;
  QString keys_;
  std::function<std::string(const Scenario&, const Scenario&)> describe_;  ///< a typed edit's, else none
  qint64 when_;
  bool first_ = true;
};

EditHistory::EditHistory(std::function<void(const Scenario&)> restore, QObject* parent)
    : QObject(parent), restore_(std::move(restore)), stack_(new QUndoStack(this)) {}

void EditHistory::reset(const Scenario& state) {
  stack_->clear();
  state_ = state;
}

std::string EditHistory::describe(const Scenario& before, const Scenario& after, std::string* keys) {
  const nlohmann::json a = scenarioToJson(before).flatten(), b = scenarioToJson(after).flatten();
  std::vector<std::string> changed;
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key()) || a.at(it.key()) != it.value()) changed.push_back(it.key());
  for (auto it = a.begin(); it != a.end(); ++it)
    if (!b.contains(it.key())) changed.push_back(it.key());
  if (keys) {
    keys->clear();
    for (const std::string& k : changed) *keys += k + ";";
  }
  if (changed.empty()) return {};
  if (changed.size() == 1) {
    const std::string& k = changed.front();
    return leaf(k) + " " + (a.contains(k) ? valueText(a.at(k)) : "none") + " → " + (b.contains(k) ? valueText(b.at(k)) : "none");
  }
  // Many: the parts they are in ("plant.friction", "k1"), each "on" when it is new, "off" when gone.
  struct Part {
    std::string name;
    bool was = false, is = false;
  };
  std::vector<Part> parts;
  for (const std::string& k : changed) {
    std::string name = leaf(k);
    if (k.find("/gains/") == std::string::npos) {
      const std::size_t first = name.find('.');
      const std::size_t second = first == std::string::npos ? first : name.find('.', first + 1);
      if (second != std::string::npos) name.resize(second);
    }
    auto it = std::find_if(parts.begin(), parts.end(), [&](const Part& p) { return p.name == name; });
    if (it == parts.end()) it = parts.insert(parts.end(), Part{name});
    it->was = it->was || a.contains(k);
    it->is = it->is || b.contains(k);
  }
  std::string text = std::to_string(changed.size()) + " settings: ";
  for (std::size_t i = 0; i < parts.size() && i < 4; ++i)
    text += (i == 0 ? "" : ", ") + parts[i].name + (!parts[i].was ? " on" : !parts[i].is ? " off" : "");
  return text + (parts.size() > 4 ? ", …" : "");
}

void EditHistory::record(const Scenario& now, const std::string& action, const Change& change) {
  if (restoring_) return;
  std::string keys = change.keys;
  const std::string text = change.describe ? change.describe(state_, now) : describe(state_, now, &keys);
  if (text.empty()) return;
  // A named action is never merged: two Resets in a row are two entries. An edit of a path's
  // points is told by its action alone ("move waypoint 3"), not by the coordinates it moved.
  bool points_only = !action.empty();  // keys: "KEY;KEY;…", never empty here (text is not)
  for (std::size_t at = 0; points_only && at < keys.size(); at = keys.find(';', at) + 1)
    points_only = keys.compare(at, 19, "/trajectory/points/") == 0;
  const QString label = QString::fromStdString(action.empty() ? text : points_only ? action : action + ": " + text);
  Scenario before = std::exchange(state_, now);
  stack_->push(new EditCommand(this, std::move(before), now, label, action.empty() ? QString::fromStdString(keys) : QString(),
                               change.describe));
}

void EditHistory::apply(const Scenario& state) {
  state_ = state;
  restoring_ = true;
  restore_(state);
  restoring_ = false;
}

}  // namespace wmr::ui
