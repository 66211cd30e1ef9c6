// One QApplication for the whole suite, on the offscreen platform so no display is needed.
#include <QApplication>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <memory>

namespace {
class QtEnvironment : public ::testing::Environment {
public:
    void SetUp() override
    {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        QStandardPaths::setTestModeEnabled(true);
        static int argc = 1;
        static char name[] = "radar-tests";
        static char *argv[] = {name, nullptr};
        // Settings written by the tests (layout, plot settings, wizard fields) stay out of the
        // user's, and out of the other suites' that may run at the same time.
        qputenv("XDG_CONFIG_HOME", m_config.path().toLocal8Bit());
        m_app = std::make_unique<QApplication>(argc, argv);
        QApplication::setOrganizationName("radar-workbench-tests");
        // The suite's own name (app_tests, widgets_tests, ...), from the running executable.
        QApplication::setApplicationName(QFileInfo(QApplication::applicationFilePath()).completeBaseName());
    }
    void TearDown() override { m_app.reset(); }

private:
    QTemporaryDir m_config;
    std::unique_ptr<QApplication> m_app;
};

[[maybe_unused]] const auto *registered = ::testing::AddGlobalTestEnvironment(new QtEnvironment);
} // namespace
