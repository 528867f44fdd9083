// The kill test's child (test_recovery): autosaves a project in a loop, changing it before each
// autosave, and prints "saved STEP REVISION" after each one has completed, until it is killed
// or has made STEPS autosaves (then it closes cleanly, which removes its recovery file).
//   autosave_child RECOVERY_FOLDER DATABASE_FOLDER PROJECT_PATH [STEPS]

#include "ProjectSamples.h"
#include "project/ProjectRecovery.h"

#include <QCoreApplication>
#include <QStringList>

#include <cstdio>

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() < 4) {
        std::fputs("usage: autosave_child RECOVERY_FOLDER DATABASE_FOLDER PROJECT_PATH [STEPS]\n",
                   stderr);
        return 1;
    }
    const int steps = args.size() > 4 ? args[4].toInt() : -1;
    ms::Project project = ms::test::sampleProject(args[2], args[3]);
    ms::ProjectRecovery recovery(args[1]);
    std::printf("recovery %s\n", qPrintable(recovery.recoveryFile()));
    std::fflush(stdout);
    for (int step = 1; steps < 0 || step <= steps; ++step) {
        ms::test::mutateProject(project, step);
        // Said before the write, so that the test can tell a kill mid-write from one between.
        std::printf("writing %d\n", step);
        std::fflush(stdout);
        const ms::Status saved = recovery.autosave(project);
        if (!saved) {
            std::fprintf(stderr, "%s\n", qPrintable(saved.error()));
            return 2;
        }
        // Printed only once the autosave is complete: what the test may expect to restore.
        std::printf("saved %d %llu\n", step, static_cast<unsigned long long>(project.revision()));
        std::fflush(stdout);
    }
    return 0;
}
