#pragma once
// Which widget a key belongs to when the window's shortcuts and a focused control both want it.
// Qt gives a focused line edit every key it can edit with first (a spin box's Ctrl+E is "end of
// line" on X11), and a window-wide Space shortcut wins over a focused tick box. This filter, on
// the application, settles both for one window:
// - a window command (a menu action's Ctrl or function-key shortcut) fires even while a spin box
//   or line edit has the focus, unless it is one of the standard editing keys (copy, paste, cut,
//   select all, delete, and a text box's own undo and redo), which stay the box's; a spin box's
//   Ctrl+Z is the window's undo;
// - Space goes to a focused control that uses it (a button, a tick box, a combo box, a table,
//   a text box), and plays or pauses the robot view everywhere else.

#include <vector>

#include <QObject>
#include <QPointer>

class QAction;
class QWidget;

namespace wmr::ui {

class ShortcutRouter : public QObject {
 public:
  /// Filters the application's events for `window`, whose menu actions are `commands`.
  ShortcutRouter(QWidget* window, QObject* parent);
  void addCommand(QAction* action) { commands_.push_back(action); }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QPointer<QWidget> window_;
  std::vector<QPointer<QAction>> commands_;
};

}  // namespace wmr::ui
