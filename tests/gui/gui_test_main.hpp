#pragma once
// QtTest main for the window tests: the offscreen platform unless QT_QPA_PLATFORM says otherwise
// (xcb under Xvfb), a 3.3 core default surface format (before the application),
// the figures' font, and a private settings folder so that no test sees another's layout or
// recent files.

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
    QApplication app(argc, argv);                                                   \
    QApplication::setFont(QFont("DejaVu Sans", 10));                                \
    QCoreApplication::setOrganizationName("wmr-tuner-tests");                       \
    QCoreApplication::setApplicationName("wmr-tuner-tests");                        \
    TestClass test;                                                                 \
    return QTest::qExec(&test, argc, argv);                                         \
  }
