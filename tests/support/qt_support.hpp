#pragma once
// Qt set-up and waiting shared by the UI tests, the window tests and the GUI benchmark.

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QTimer>

namespace wmr::testing {

/// Before the QApplication exists: Qt's offscreen platform unless QT_QPA_PLATFORM says otherwise
/// (xcb under Xvfb for the window tests), and a 3.3 core default surface format for the robot
/// view's QOpenGLWidget.
inline void prepareQtApplication() {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  QSurfaceFormat::setDefaultFormat(format);
}

/// Runs the event loop until pred() holds; false after timeout_ms (a guard against a hang). The
/// loop sleeps between events, as the window's own does (a busy loop here would take a core from
/// the workers it waits for); a 5 ms timer wakes it to look at pred() and the clock.
template <class Pred>
bool waitFor(Pred pred, int timeout_ms = 20000) {
  QElapsedTimer clock;
  clock.start();
  QTimer tick;
  tick.start(5);
  while (!pred()) {
    if (clock.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
  }
  return true;
}

}  // namespace wmr::testing
