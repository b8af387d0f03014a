#pragma once
// QtTest main for the window tests: the offscreen platform unless QT_QPA_PLATFORM says otherwise
// (xcb under Xvfb), a 3.3 core default surface format (before the application),
// the figures' font, and a private settings and data folder so that no test sees another's
// layout, recent files or recovery file.

#include <QApplication>
#include <QFont>
#include <QTemporaryDir>
#include <QtTest>

#include "support/qt_support.hpp"

#define WMR_GUI_TEST_MAIN(TestClass)                                                \
  int main(int argc, char** argv) {                                                 \
    wmr::testing::prepareQtApplication();                                           \
    QTemporaryDir config;                                                           \
    qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());                        \
    /* The recovery file too: a folder of the run's own unless a test hands one on. */ \
    if (qEnvironmentVariableIsEmpty("WMR_TEST_DATA_HOME"))                          \
      qputenv("XDG_DATA_HOME", config.path().toLocal8Bit());                        \
    else                                                                            \
      qputenv("XDG_DATA_HOME", qgetenv("WMR_TEST_DATA_HOME"));                      \
    QApplication app(argc, argv);                                                   \
    QApplication::setFont(QFont("DejaVu Sans", 10));                                \
    QCoreApplication::setOrganizationName("wmr-tuner-tests");                       \
    QCoreApplication::setApplicationName("wmr-tuner-tests");                        \
    TestClass test;                                                                 \
    return QTest::qExec(&test, argc, argv);                                         \
  }
