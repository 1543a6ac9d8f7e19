#pragma once
// main() for GUI tests: the OpenGL surface format must be set before QApplication (STACK.md),
// and settings go to a temporary folder so tests never read or write the user's.
#include <QApplication>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "widgets/VtkBridgeWidget.h"

#define FIVRS_GUI_TEST_MAIN(TestClass)                               \
  int main(int argc, char** argv) {                                  \
    QTemporaryDir settingsHome;                                      \
    qputenv("XDG_CONFIG_HOME", settingsHome.path().toLocal8Bit());   \
    fivrs::VtkBridgeWidget::installDefaultSurfaceFormat();           \
    QApplication app(argc, argv);                                    \
    QApplication::setOrganizationName("FIVRS-tests");                \
    QApplication::setApplicationName(#TestClass);                    \
    TestClass test;                                                  \
    return QTest::qExec(&test, argc, argv);                          \
  }
