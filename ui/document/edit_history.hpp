#pragma once
// Undo and redo of what the user edits: the gains and every setting a scenario file holds (robot,
// reference, start, timing, controller, plant, uncertainty), on a QUndoStack. Each entry is the
// whole edited scenario before and after one change, so that undo restores it to the last bit
// (a PSO result applied, a value a box shows rounded). Its text says what changed by the file's
// key ("k1 0.3 → 0.6", "robot.mass_kg 0.65 → 0.7"); the history view lists them.
//
// A slider drag or a run of arrow-key steps on the same setting is one entry: a change of the
// same keys within kMergeMs of the last one merges into it. Loading a case, a scenario or a
// session starts a new history.

#include <functional>
#include <string>

#include <QObject>

#include "scenario/scenario.hpp"

class QUndoStack;

namespace wmr::ui {

class EditHistory : public QObject {
 public:
  static constexpr qint64 kMergeMs = 1000;

  /// `restore` puts a state on the panels (and runs it) when the user undoes or redoes.
  EditHistory(std::function<void(const Scenario&)> restore, QObject* parent);

  QUndoStack* stack() const { return stack_; }
  /// A new document: `state` is where the history starts, with no entries.
  void reset(const Scenario& state);
  /// What an edit that knows what it changed tells the history (a typed edit: a gain, a number
  /// by its key path): the keys it changed, for merging ("controller.gains.k1"), and the text
  /// of a change from `before` to `after` (also for a merged drag). Without one the history finds
  /// both in the scenario files' difference (describe()).
  struct Change {
    std::string keys;
    std::function<std::string(const Scenario& before, const Scenario& after)> describe;
  };
  /// After an edit: records the change from the last state to `now`, if anything changed.
  /// `action` names a change of many settings at once ("Reset gains", "Apply best gains").
  void record(const Scenario& now, const std::string& action = {}, const Change& change = {});
  /// The state the panels hold as far as the history knows.
  const Scenario& state() const { return state_; }
  /// True while a state is being restored (the panels' edits then are not recorded).
  bool restoring() const { return restoring_; }

  /// "k1 0.3 → 0.6", "robot.mass_kg 0.65 → 0.7", or for many keys of the scenario file the parts
  /// they are in, "24 settings: plant.robot on, plant.friction on, plant.disturbance on, …"
  /// ("on": new, "off": gone); empty when nothing changed.
  static std::string describe(const Scenario& before, const Scenario& after, std::string* keys = nullptr);

 private:
  friend class EditCommand;
  void apply(const Scenario& state);

  std::function<void(const Scenario&)> restore_;
  QUndoStack* stack_;
  Scenario state_;
  bool restoring_ = false;
};

}  // namespace wmr::ui
