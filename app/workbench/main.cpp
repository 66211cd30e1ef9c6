// radar-workbench: the Qt GUI for live lab tuning (docs/cli.md).
#include "benchmark.h"
#include "characterizemenu.h"
#include "mainwindow.h"
#include "mapfeeder.h"
#include "options.h"
#include "session.h"

#include "radar/version.h"

#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTimer>
#include <QTranslator>

#include <cstdio>
#include <cstdlib>
#include <memory>

using namespace radar::workbench;

namespace {
// Qt's own GUI options are consumed by QApplication; they must not trip our parser, which runs
// before it (so --help and bad usage work without a display).
QStringList withoutQtOptions(int argc, char **argv)
{
    static const QStringList withValue{"-platform", "-platformpluginpath", "-platformtheme", "-plugin", "-style",
                                       "-stylesheet", "-display", "-qwindowgeometry", "-qwindowtitle", "-qwindowicon",
                                       "-geometry", "-title"};
    static const QStringList flags{"-reverse", "-nograb", "-dograb", "-sync", "-widgetcount"};
    QStringList out;
    for (int i = 0; i < argc; ++i) {
        const QString a = QString::fromLocal8Bit(argv[i]);
        if (i > 0 && withValue.contains(a)) {
            ++i;
            continue;
        }
        if (i > 0 && flags.contains(a))
            continue;
        out << a;
    }
    return out;
}

bool hasDisplay(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        if (QByteArray(argv[i]) == "-platform")
            return true;
    return !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") || !qEnvironmentVariableIsEmpty("DISPLAY") ||
           !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

void installTranslators(QApplication &app, const QString &requested)
{
    QString lang = requested;
    if (lang.isEmpty())
        lang = QSettings().value(QStringLiteral("language")).toString();
    if (lang.isEmpty())
        lang = QLocale::system().name().left(2);
    if (lang != QLatin1String("cs"))
        return; // English is the source language
    auto *ours = new QTranslator(&app);
    if (ours->load(QStringLiteral(":/i18n/workbench_cs.qm")))
        app.installTranslator(ours);
    auto *qt = new QTranslator(&app);
    if (qt->load(QStringLiteral("qtbase_cs"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(qt);
    QLocale::setDefault(QLocale(QLocale::Czech));
}
} // namespace

int main(int argc, char **argv)
{
    Options options;
    QString message;
    switch (parseOptions(withoutQtOptions(argc, argv), options, message)) {
    case ParseResult::Help:
    case ParseResult::Version:
        std::fputs(qPrintable(message), stdout);
        return 0;
    case ParseResult::Error:
        std::fprintf(stderr, "radar-workbench: %s\n", qPrintable(message));
        return 2;
    case ParseResult::Run:
        break;
    }
    if (!hasDisplay(argc, argv)) {
        std::fprintf(stderr, "radar-workbench: no display found; run it in a desktop session, under xvfb-run, "
                             "or with -platform offscreen\n");
        return 1;
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("radar-workbench"));
    QApplication::setApplicationName(QStringLiteral("radar-workbench"));
    QApplication::setApplicationVersion(QLatin1String(radar::kVersion));
    // Ties the windows to the installed desktop entry (icon, name) on Wayland and in docks.
    QGuiApplication::setDesktopFileName(QStringLiteral("org.radarworkbench.Workbench"));
    installTranslators(app, options.language);

    Session session;
    if (options.map)
        session.enableMap(); // a sink before the first frame: the map misses none
    QString error;
    if (!session.start(options, error)) {
        std::fprintf(stderr, "radar-workbench: %s\n", qPrintable(error));
        return 1;
    }
    MainWindow window(&session);
    if (session.map())
        window.showMap(session.map());
    // Screenshots and measurements use the default layout, not the user's saved one.
    if (options.screenshotPath.isEmpty() && options.benchmarkS < 0)
        window.restoreLayout();
    window.show();
    if (!options.characterize.isEmpty() && !radar::wizards::startCharacterize(options.characterize, options.characterizeArgs, &window,
                                                                              session.client(), session.embedded(), error)) {
        std::fprintf(stderr, "radar-workbench: %s\n", qPrintable(error));
        return 2;
    }

    int exitCode = 0;
    if (options.quitAfterS > 0) {
        QTimer::singleShot(static_cast<int>(options.quitAfterS * 1000), &app, [&] {
            if (!options.screenshotPath.isEmpty() && !radar::wizards::screenshotTarget(&window)->grab().save(options.screenshotPath)) {
                std::fprintf(stderr, "radar-workbench: cannot write the screenshot %s\n", qPrintable(options.screenshotPath));
                exitCode = 1;
            }
            QApplication::quit();
        });
    }
    std::unique_ptr<Benchmark> bench;
    if (options.benchmarkS > 0) {
        bench = std::make_unique<Benchmark>(&session, &window, options.benchmarkS);
        bench->start();
    }
    const int rc = QApplication::exec();
    session.stop();
    if (!options.exportMapPrefix.isEmpty() && session.map()) {
        QString why;
        if (!session.map()->waitIdle(120000))
            why = QStringLiteral("the map was still being built after 120 s");
        else if (session.map()->exportMap(options.exportMapPrefix, why))
            std::fprintf(stderr, "radar-workbench: map written to %s.yaml, .pgm and .png\n", qPrintable(options.exportMapPrefix));
        if (!why.isEmpty()) {
            std::fprintf(stderr, "radar-workbench: --export-map %s: %s\n", qPrintable(options.exportMapPrefix), qPrintable(why));
            exitCode = 1;
        }
    }
    return exitCode != 0 ? exitCode : rc;
}
