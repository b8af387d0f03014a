#pragma once
// In a panel that scrolls, a spin box, combo box or slider under the pointer would take the
// wheel meant for the panel and change its value on the way (issue 15: a bound went from 0.1 to
// 7.1 while the user scrolled the tuning dock). This filter hands the wheel of a box without the
// focus to the scroll area it sits in; a focused box keeps it.

#include <QObject>

namespace wmr::ui {

class WheelGuard : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
};

}  // namespace wmr::ui
