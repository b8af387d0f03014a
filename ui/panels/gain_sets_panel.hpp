#pragma once
// Named gain sets in the window (issue 15): store the gains on the sliders under a name, recall a
// set onto the sliders (exactly, with its controller), rename (F2), delete, and import
// or export a library file (io/gain_sets.hpp). The sets travel with the session.

#include <QWidget>

#include "io/gain_sets.hpp"
#include "scenario/registry.hpp"

class QLineEdit;
class QListWidget;
class QPushButton;
class QLabel;

namespace wmr::ui {

class GainSetsPanel : public QWidget {
  Q_OBJECT

 public:
  /// registry: tells which controllers read λ and μ (shown in a set's tooltip).
  explicit GainSetsPanel(const Registry& registry, QWidget* parent = nullptr);

  const GainLibrary& sets() const { return sets_; }
  void setSets(GainLibrary sets);
  /// Adds `set` under the name typed (or "set N"); a name already used is refused with a message.
  bool store(GainSet set);
  /// Adds a library's sets; a name already used gets " (2)", " (3)", … Returns how many came in.
  std::size_t merge(const GainLibrary& more);
  /// The set selected, or -1.
  int selected() const;

  QListWidget* list() const { return list_; }
  QLineEdit* nameBox() const { return name_; }
  QPushButton* storeButton() const { return store_; }
  QPushButton* applyButton() const { return apply_; }
  QLabel* messageLabel() const { return message_; }

 Q_SIGNALS:
  void storeRequested();           ///< the window hands store() the gains on the sliders
  void applyRequested(int index);  ///< put set `index` on the sliders
  void importRequested();
  void exportRequested();
  void changed();                  ///< the library changed (for the session's "modified")

 private:
  const Registry& registry_;
  void rebuild();
  void showMessage(const QString& text);
  /// Whether a set other than `except` is called `name`.
  bool nameTaken(const std::string& name, const GainSet* except = nullptr) const;

  GainLibrary sets_;
  QListWidget* list_;
  QLineEdit* name_;
  QPushButton *store_, *apply_, *delete_, *import_, *export_;
  QLabel* message_;
};

}  // namespace wmr::ui
