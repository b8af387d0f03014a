// GoogleTest main for the UI tests: a QApplication (offscreen unless QT_QPA_PLATFORM says
// otherwise, e.g. xcb under Xvfb for the window tests), a 3.3 core default surface format for
// QOpenGLWidget (set before the application), and the figures' font.

#include <QApplication>
#include <QFont>
#include <gtest/gtest.h>

#include "support/qt_support.hpp"

int main(int argc, char** argv) {
  wmr::testing::prepareQtApplication();
  QApplication app(argc, argv);
  QApplication::setFont(QFont("DejaVu Sans", 10));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
