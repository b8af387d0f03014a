#pragma once
// In a panel that scrolls, a spin box, combo box or slider under the pointer would take the
// wheel meant for the panel and change its value on the way (issue 15: a bound went from 0.1 to
// 7.1 while the user scrolled the tuning dock). This filter, on the application for one window,
// hands the wheel of such a box without the focus to the scroll area it sits in (or, in none,
// drops it), so that boxes made later (an optimiser's options) are covered too; a focused box
// keeps it. And such a box takes the focus by a click or Tab only, never by the wheel (issue 27:
// Qt's default for spin and combo boxes gave them the focus by a spontaneous wheel first).

#include <QObject>
#include <QPointer>

class QWidget;

namespace wmr::ui {

class WheelGuard : public QObject {
 public:
  /// Filters the application's wheel events for the boxes of `window`.
  WheelGuard(QWidget* window, QObject* parent);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QPointer<QWidget> window_;
};

}  // namespace wmr::ui
