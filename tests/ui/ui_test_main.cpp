// GoogleTest main for the UI tests: a QApplication (offscreen unless QT_QPA_PLATFORM says
// otherwise, e.g. xcb under Xvfb for the window tests), a 3.3 core default surface format for
// QOpenGLWidget (set before the application, STACK.md pitfall 8), and the figures' font.

#include <QApplication>
#include <QFont>
#include <QSurfaceFormat>
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication app(argc, argv);
  QApplication::setFont(QFont("DejaVu Sans", 10));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
