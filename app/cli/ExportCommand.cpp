#include "cli/Cli.h"
#include "cli/DeliveryOptions.h"

#include "io/LibraryPath.h"
#include "io/MotionFile.h"
#include "project/ProjectFile.h"
#include "project/ProjectMotion.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(Cli)
};

} // namespace

// A saved project's composition as it was edited in the window, for a pipeline's batch: the
// project's character and export options, each overridden by an option given here.
int Cli::exportProject(const QStringList &arguments)
{
    QStringList args = arguments;
    QString outPath;
    if (!takeOption(args, u"--out"_qs, outPath))
        return fail(Tr::tr("--out needs a value"));
    // Read first, so that the options given override the project's.
    if (args.isEmpty() || args.front().startsWith(u"--"_qs))
        return fail(Tr::tr("usage: export PROJECT.msproj --out OUT.(bvh|fbx|glb) [--rig "
                           "CHARACTER] [--fps N] [--frames FIRST-LAST] [--units cm|m] [--up y|z] "
                           "[--root keep|origin|in-place [--root-bone]]"));
    const QString projectPath = args.takeFirst();
    const Result<OpenedProject> opened = ProjectFile::read(projectPath);
    if (!opened)
        return fail(opened.error());
    DeliveryOptions delivery;
    delivery.file = opened->project.exportOptions();
    if (const QString why = takeDeliveryOptions(args, delivery); !why.isEmpty())
        return fail(why);
    if (outPath.isEmpty() || !args.isEmpty())
        return fail(Tr::tr("export takes PROJECT.msproj and --out OUT (and the export options)"));
    if (const QString why = exportProblem(outPath); !why.isEmpty())
        return fail(why);
    if (const QString note = ignoredOptions(delivery, outPath); !note.isEmpty())
        err() << "motionsketch-cli: " << note << Qt::endl;
    if (!opened->missingDatabase.isEmpty())
        return fail(Tr::tr("%1: its database folder %2 is not there")
                        .arg(projectPath, opened->missingDatabase));
    // The library's own clips are the user's data: an export never goes over one.
    if (!LibraryPath::placeInside(opened->project.databaseFolder(), outPath).isEmpty() &&
        QFileInfo::exists(outPath) && MotionFile::canImport(outPath))
        return fail(Tr::tr("%1 is a clip of the project's motion database: write the motion "
                           "elsewhere")
                        .arg(outPath));

    Result<Motion> motion = composedMotion(opened->project, delivery.rig, delivery.rigFrame);
    if (!motion)
        return fail(Tr::tr("%1: %2").arg(QFileInfo(projectPath).fileName(), motion.error()));
    motion->setName(QFileInfo(outPath).completeBaseName());
    Motion written;
    if (const Status saved = MotionFile::save(*motion, outPath, delivery.file, &written); !saved)
        return fail(saved.error());
    return reportWritten(outPath, written,
                         {{u"project"_qs, projectPath}, {u"export"_qs, delivery.file.toJson()}});
}

} // namespace ms
