#include "input/shortcut_router.hpp"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace wmr::ui {

namespace {

bool editsText(const QWidget* w) {
  return qobject_cast<const QLineEdit*>(w) || qobject_cast<const QAbstractSpinBox*>(w) ||
         qobject_cast<const QTextEdit*>(w) || qobject_cast<const QPlainTextEdit*>(w);
}

/// A control that does something with Space when it has the focus.
bool usesSpace(const QWidget* w) {
  return editsText(w) || qobject_cast<const QAbstractButton*>(w) || qobject_cast<const QComboBox*>(w) ||
         qobject_cast<const QAbstractItemView*>(w);
}

/// A key the focused box keeps. A spin box's text undo is not among them: its value is the
/// window's to undo (a typed gain is an edit in the window's history).
bool isEditingKey(const QKeyEvent* e, const QWidget* focus) {
  for (const QKeySequence::StandardKey k : {QKeySequence::Copy, QKeySequence::Cut, QKeySequence::Paste, QKeySequence::SelectAll,
                                            QKeySequence::Delete})
    if (e->matches(k)) return true;
  const bool spin_box = qobject_cast<const QAbstractSpinBox*>(focus) || (focus && qobject_cast<const QAbstractSpinBox*>(focus->parentWidget()));
  return !spin_box && (e->matches(QKeySequence::Undo) || e->matches(QKeySequence::Redo));
}

}  // namespace

ShortcutRouter::ShortcutRouter(QWidget* window, QObject* parent) : QObject(parent), window_(window) {
  qApp->installEventFilter(this);
}

bool ShortcutRouter::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::ShortcutOverride || !window_) return QObject::eventFilter(watched, event);
  QWidget* focus = QApplication::focusWidget();
  if (!focus || focus->window() != window_ || watched != focus) return QObject::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  const Qt::KeyboardModifiers modifiers = key->modifiers() & ~Qt::KeypadModifier;
  if (key->key() == Qt::Key_Space && modifiers == Qt::NoModifier) {
    if (!usesSpace(focus)) return false;  // the window's Play / pause
    key->accept();                        // the control's own Space
    return true;
  }
  if (!editsText(focus) && !editsText(focus->parentWidget())) return QObject::eventFilter(watched, event);
  const bool command_key = (modifiers & (Qt::ControlModifier | Qt::AltModifier)) || (key->key() >= Qt::Key_F1 && key->key() <= Qt::Key_F35);
  if (!command_key || isEditingKey(key, focus)) return QObject::eventFilter(watched, event);
  const QKeySequence pressed(static_cast<int>(modifiers) | key->key());
  for (const QPointer<QAction>& a : commands_) {
    if (!a || !a->isEnabled()) continue;
    for (const QKeySequence& s : a->shortcuts())
      if (s.matches(pressed) == QKeySequence::ExactMatch) {
        key->ignore();  // not the box's: the shortcut fires
        return true;
      }
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace wmr::ui
