#include "document/wheel_guard.hpp"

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

WheelGuard::WheelGuard(QWidget* window, QObject* parent) : QObject(parent), window_(window) { qApp->installEventFilter(this); }

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::Wheel || !window_) return QObject::eventFilter(watched, event);
  auto* box = qobject_cast<QWidget*>(watched);
  const bool takes_wheel =
      // A QSlider, not any QAbstractSlider: a scroll bar is one, and the scroll area hands the wheel to it.
      qobject_cast<QAbstractSpinBox*>(box) || qobject_cast<QComboBox*>(box) || qobject_cast<QSlider*>(box);
  if (!takes_wheel || box->hasFocus() || box->window() != window_) return QObject::eventFilter(watched, event);
  // The nearest scroll area gets the wheel, as if the pointer were on the panel's background.
  for (QWidget* p = box->parentWidget(); p; p = p->parentWidget())
    if (auto* area = qobject_cast<QAbstractScrollArea*>(p)) {
      QCoreApplication::sendEvent(area->viewport(), event);
      return true;
    }
  return QObject::eventFilter(watched, event);  // in no scroll area: the box's own wheel
}

}  // namespace wmr::ui
