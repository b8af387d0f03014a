#pragma once
// The window's document: the case being edited (CaseDocument: the one edited scenario, what it
// was when loaded, its undo history), the run on screen, the pinned baseline, the last tuning
// record, the session file, and what is unsaved. The window shows it and its panels edit it;
// everything here is plain state and decisions with no widget (so a test can drive it without a
// window).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QString>

#include "document/case_document.hpp"
#include "io/report_io.hpp"
#include "io/session_io.hpp"
#include "scenario/case_run.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr::ui {

using CaseRunPtr = std::shared_ptr<const CaseRun>;
using TuningRecordPtr = std::shared_ptr<const TuningRecord>;

class SessionDocument {
 public:
  /// builtins: the six paper cases, in the menu's order; at least one.
  explicit SessionDocument(std::vector<Scenario> builtins);

  const std::vector<Scenario>& builtins() const { return builtins_; }
  std::vector<std::string> builtinNames() const;
  const Scenario* builtin(const std::string& name) const;  ///< nullptr if there is none of that name

  /// A scenario replaces the one being edited (CaseDocument::load: a new history). case_name: the
  /// built-in case, or empty for a file. Clears "edited".
  void load(const Scenario& scenario, std::string case_name);
  /// The case being edited, and its edits.
  CaseDocument& edits() { return case_; }
  const CaseDocument& edits() const { return case_; }

  void setResult(CaseRunPtr result) { result_ = std::move(result); }
  const CaseRunPtr& result() const { return result_; }
  void setBaseline(CaseRunPtr baseline) { baseline_ = std::move(baseline); }
  const CaseRunPtr& baseline() const { return baseline_; }
  void setTuning(TuningRecordPtr record) { tuning_ = std::move(record); }
  const TuningRecordPtr& tuning() const { return tuning_; }

  /// Unsaved state: `modified` is anything a session file holds (asked about on closing);
  /// `edited` is a change of the gains or the scenario (asked about before loading another).
  bool modified() const { return modified_; }
  bool edited() const { return edited_; }
  void markModified() {
    modified_ = true;
    ++changes_;
  }
  void markEdited() {
    edited_ = modified_ = true;
    ++changes_;
  }
  /// The recovery file (RecoveryFile) after a crash: whether it is to be written now — something
  /// is unsaved and it changed since the last write (or `force`, or the file is gone) — and that
  /// it was. Removing it is due when nothing is unsaved.
  bool recoveryDue(bool force, bool file_exists) const {
    return modified_ && (force || changes_ != recovered_changes_ || !file_exists);
  }
  void markRecovered() { recovered_changes_ = changes_; }
  /// Before Ctrl+S writes the session's file: the question to ask when the file holds another
  /// case now (another window or program saved it there), else none (it holds this case, or
  /// nothing: gone). `registry` reads the file.
  std::optional<QString> overwriteQuestion(const QString& path, const Registry& registry) const;
  /// Loaded or saved as this session file: nothing unsaved.
  void markSaved(const QString& path);
  void markClean() { modified_ = edited_ = false; }
  const QString& path() const { return path_; }
  /// Another case or file replaced the session's: Ctrl+S has no file to write until saved as one.
  void forgetPath() { path_.clear(); }

  /// The session file's content: the case as edited, the baseline, and the PSO panel's request.
  Session session(const TuningRequest& request, const std::array<std::size_t, 2>& cloud) const;
  /// The report's case: the run on screen, with the tuning record when its gains are the best found.
  CaseResult reportCase() const;
  /// The scenarios a PSO run tunes: the case as edited, then each built-in case of
  /// request.joint_with (not the edited one again) with its own file's settings (its FOPID memory
  /// too) and the edited controller and gains (Scenario::withTuningOf).
  std::vector<Scenario> tuningScenarios(const TuningRequest& request) const;

 private:
  std::vector<Scenario> builtins_;
  CaseDocument case_;
  CaseRunPtr result_, baseline_;
  TuningRecordPtr tuning_;
  QString path_;
  bool modified_ = false;
  bool edited_ = false;
  std::uint64_t changes_ = 0, recovered_changes_ = 0;  ///< marks so far, and as of the last recovery write
};

/// A report's text in the format its file name's extension says: .json, .md or .csv. Throws
/// std::invalid_argument naming the file and the extension otherwise.
std::string reportForExtension(const std::vector<CaseResult>& cases, const std::string& version, const QString& path);

}  // namespace wmr::ui
