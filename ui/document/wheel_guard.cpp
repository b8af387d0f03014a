#include "document/wheel_guard.hpp"

#include <QAbstractScrollArea>
#include <QCoreApplication>
#include <QEvent>
#include <QWheelEvent>
#include <QWidget>

namespace wmr::ui {

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::Wheel) return QObject::eventFilter(watched, event);
  auto* box = qobject_cast<QWidget*>(watched);
  if (box == nullptr || box->hasFocus()) return QObject::eventFilter(watched, event);
  // The nearest scroll area gets the wheel, as if the pointer were on the panel's background.
  for (QWidget* p = box->parentWidget(); p; p = p->parentWidget())
    if (auto* area = qobject_cast<QAbstractScrollArea*>(p)) {
      QCoreApplication::sendEvent(area->viewport(), event);
      return true;
    }
  event->ignore();
  return true;
}

}  // namespace wmr::ui
