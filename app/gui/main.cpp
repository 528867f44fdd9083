#include "gui/AppSettings.h"
#include "gui/MainWindow.h"
#include "gui/ProjectController.h"
#include "i18n/Translations.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include "playback/Playback.h"

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MotionSketch"));
    QApplication::setApplicationName(QStringLiteral("MotionSketch"));
    QApplication::setApplicationVersion(QStringLiteral(MOTIONSKETCH_VERSION));
    // Before any text is made: the language chosen in Settings, or else the system's.
    ms::Translations::apply(ms::AppSettings::language());

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "Sketch-based motion search and editing"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        QStringLiteral("file"),
        QApplication::translate("main",
                                "A project (.msproj), a motion file or a sketch (.json) to open"),
        QStringLiteral("[files...]"));
    QCommandLineOption database(
        QStringLiteral("db"),
        QApplication::translate("main", "A folder of motion files to index and search"),
        QStringLiteral("folder"));
    parser.addOption(database);
    QCommandLineOption quitAfter(
        QStringLiteral("quit-after"),
        QApplication::translate("main", "Quit after <ms> milliseconds (for smoke tests)"),
        QStringLiteral("ms"));
    parser.addOption(quitAfter);
    QCommandLineOption autosaveMs(
        QStringLiteral("autosave-ms"),
        QApplication::translate("main", "Autosave every <ms> milliseconds (10000 unless told)"),
        QStringLiteral("ms"));
    parser.addOption(autosaveMs);
    parser.process(app);

    // A smoke test's end: out of every event loop, the main one and any dialog's (an error or
    // a question about unsaved changes would wait for ever with no one to answer it). Set
    // before anything can ask.
    bool quitting = false;
    if (parser.isSet(quitAfter))
        QTimer::singleShot(parser.value(quitAfter).toInt(), &app, [&quitting] {
            quitting = true;
            QCoreApplication::exit(0);
        });

    const bool firstStart = ms::MainWindow::isFirstStart();
    ms::MainWindow window;
    window.show();
    if (parser.isSet(autosaveMs))
        window.projects()->setAutosaveInterval(parser.value(autosaveMs).toInt());
    // What a session that did not close left behind is offered first.
    const bool restored = window.projects()->offerRecovery();
    if (parser.isSet(database))
        window.openDatabase(parser.value(database));
    else if (firstStart && !restored && parser.positionalArguments().isEmpty())
        // A new user lands on a result: the demo library and the sample sketch, searched.
        QTimer::singleShot(0, &window, [&window] { window.openDemo(true); });
    // In order: a project, then a sketch drawn over it, say.
    for (const QString &file : parser.positionalArguments()) {
        if (file.endsWith(u".msproj"_qs, Qt::CaseInsensitive))
            window.projects()->openProject(file);
        else if (file.endsWith(u".json"_qs, Qt::CaseInsensitive))
            window.openSketch(file);
        else if (window.openMotion(file))
            window.playback()->play();
    }
    // Exiting in a dialog's loop ends that loop; app.exec() would start the main one afresh.
    if (quitting)
        return 0;
    return app.exec();
}
