#include "input/wheel_guard.hpp"

#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QSlider>
#include <QWheelEvent>
#include <QWidget>

namespace wmr::ui {

namespace {

// A QSlider, not any QAbstractSlider: a scroll bar is one, and the scroll area hands the wheel to it.
bool takesWheel(QObject* o) { return qobject_cast<QAbstractSpinBox*>(o) || qobject_cast<QComboBox*>(o) || qobject_cast<QSlider*>(o); }

/// A box whose focus policy takes the focus by the wheel (Qt's default for spin and combo boxes)
/// gets the focus from a spontaneous wheel event before any filter sees it, and so would take the
/// wheel (issue 27: effort W 0 → 100 while scrolling the PSO dock): a click or Tab only.
void clickToFocus(QWidget* box) {
  if ((box->focusPolicy() & Qt::WheelFocus) == Qt::WheelFocus) box->setFocusPolicy(Qt::StrongFocus);
}

}  // namespace

WheelGuard::WheelGuard(QWidget* window, QObject* parent) : QObject(parent), window_(window) {
  for (QWidget* w : window->findChildren<QWidget*>())
    if (takesWheel(w)) clickToFocus(w);
  qApp->installEventFilter(this);
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if ((type != QEvent::Wheel && type != QEvent::Polish) || !window_ || !takesWheel(watched))
    return QObject::eventFilter(watched, event);
  auto* box = static_cast<QWidget*>(watched);
  if (box->window() != window_) return QObject::eventFilter(watched, event);
  clickToFocus(box);  // boxes made later (an optimiser's options) are polished before they show
  if (type != QEvent::Wheel || box->hasFocus()) return QObject::eventFilter(watched, event);
  // The nearest scroll area gets the wheel, as if the pointer were on the panel's background.
  for (QWidget* p = box->parentWidget(); p; p = p->parentWidget())
    if (auto* area = qobject_cast<QAbstractScrollArea*>(p)) {
      QCoreApplication::sendEvent(area->viewport(), event);
      return true;
    }
  // In no scroll area: a box's wheel is nobody's (the robot view's speed); a slider there (its
  // time) keeps its own, as nothing else would take it.
  return qobject_cast<QSlider*>(box) ? QObject::eventFilter(watched, event) : true;
}

}  // namespace wmr::ui
