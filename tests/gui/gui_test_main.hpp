#pragma once
// QtTest main for the window tests: the offscreen platform unless QT_QPA_PLATFORM says otherwise
// (xcb under Xvfb), a 3.3 core default surface format (before the application, STACK.md pitfall 8),
// the figures' font, and a private settings folder so that no test sees another's layout or
// recent files.

#include <QApplication>
#include <QFont>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>

#define WMR_GUI_TEST_MAIN(TestClass)                                                \
  int main(int argc, char** argv) {                                                 \
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen"); \
    QTemporaryDir config;                                                           \
    qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());                        \
    QSurfaceFormat format;                                                          \
    format.setVersion(3, 3);                                                        \
    format.setProfile(QSurfaceFormat::CoreProfile);                                 \
    QSurfaceFormat::setDefaultFormat(format);                                       \
    QApplication app(argc, argv);                                                   \
    QApplication::setFont(QFont("DejaVu Sans", 10));                                \
    QCoreApplication::setOrganizationName("wmr-tuner-tests");                       \
    QCoreApplication::setApplicationName("wmr-tuner-tests");                        \
    TestClass test;                                                                 \
    return QTest::qExec(&test, argc, argv);                                         \
  }
