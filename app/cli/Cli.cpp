#include "cli/Cli.h"

#include "cli/DeliveryOptions.h"
#include "database/ShippedCatalog.h"
#include "io/MotionFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>

#include <cstdio>

namespace ms {

Cli::Cli() : m_out(stdout), m_err(stderr) {}

int Cli::fail(const QString &message)
{
    m_err << "motionsketch-cli: " << QString(message).replace(u'\n', u' ') << Qt::endl;
    return 1;
}

void Cli::printJson(const QJsonObject &object)
{
    m_out << QJsonDocument(object).toJson(QJsonDocument::Indented);
    m_out.flush();
}

bool Cli::takeOption(QStringList &args, const QString &name, QString &value)
{
    const qsizetype i = args.indexOf(name);
    if (i < 0)
        return true;
    if (i + 1 >= args.size())
        return false;
    value = args[i + 1];
    args.remove(i, 2);
    return true;
}

QSet<QString> Cli::databasePaths(const QString &folder, const QStringList &paths)
{
    const QDir root(folder);
    QSet<QString> relative;
    for (const QString &path : paths)
        relative.insert(QFileInfo(path).isAbsolute() || QFileInfo::exists(path)
                            ? root.relativeFilePath(QFileInfo(path).absoluteFilePath())
                            : path);
    return relative;
}

void Cli::warnAboutSearch(const MotionDatabase &database, const QSet<QString> &excluded)
{
    if (!database.isComplete())
        m_err << QCoreApplication::translate(
                     "Cli", "warning: the index of %1 is unfinished (an index run was stopped): "
                            "results come from the part indexed; run index again")
                     .arg(QDir::toNativeSeparators(database.folder()))
              << Qt::endl;
    QStringList names(excluded.begin(), excluded.end());
    names.sort();
    for (const QString &path : names)
        if (!database.holdsFile(path))
            m_err << QCoreApplication::translate("Cli",
                                                 "warning: --exclude %1 matches no clip of the "
                                                 "database")
                         .arg(path)
                  << Qt::endl;
}

int Cli::reportWritten(const QString &outPath, const Motion &shown, QJsonObject json)
{
    if (m_json) {
        json[u"output"_qs] = outPath;
        json[u"frames"_qs] = shown.frameCount();
        json[u"fps"_qs] = shown.fps();
        json[u"joints"_qs] = shown.jointCount();
        printJson(json);
        return 0;
    }
    m_err << QCoreApplication::translate("Cli", "wrote %1: %2 frames at %3 fps, %4 joints")
                 .arg(outPath)
                 .arg(shown.frameCount())
                 .arg(shown.fps())
                 .arg(shown.jointCount())
          << Qt::endl;
    return 0;
}

Result<MotionDatabase> Cli::openDatabase(const QString &folder, const QString &catalog)
{
    if (catalog.isEmpty())
        ShippedCatalog::refreshCache(folder);
    return MotionDatabase::open(folder, catalog);
}

QString Cli::exportProblem(const QString &path)
{
    if (MotionFile::exportSuffixes().contains(QFileInfo(path).suffix().toLower()))
        return {};
    return QCoreApplication::translate("Cli", "%1: cannot write this format (use %2)")
        .arg(path, MotionFile::exportSuffixes().join(QStringLiteral(", ")));
}

int Cli::usage()
{
    m_err
        << QCoreApplication::translate(
               "Cli",
               "usage: motionsketch-cli [--json] COMMAND ...\n"
               "  info FILE              skeleton, frames, frame rate, humanoid mapping\n"
               "  convert IN OUT         convert between motion formats (BVH, FBX, GLB)\n"
               "        [--take N] and the export options below\n"
               "  index --db DIR         scan DIR for motions, build or update its index\n"
               "  search --db DIR --sketch FILE        rank clips for each segment of a sketch\n"
               "  search --db DIR --example FILE --frames a,b,c   query by example poses\n"
               "        [--top K] [--spans N] [--exclude PATH]\n"
               "  recognize --sketch FILE [--db DIR]   stick figures and 3D readings per keyframe\n"
               "  compose --db DIR --sketch FILE --out OUT.(bvh|fbx|glb)   a new motion from the\n"
               "        [--top K]        sketch: a clip per segment, blended one into the next\n"
               "        [--transition-weight W]   how much smooth junctions count against\n"
               "                         search cost (default 1)\n"
               "        [--margin SECONDS]        matched spans widened by this for blending\n"
               "                         (default 0.5)\n"
               "        [--exclude PATH] and the export options below\n"
               "  export PROJECT.msproj --out OUT   a saved project's composition as edited,\n"
               "                         with its character and export options\n"
               "  demo-library DIR       write the built-in demo motions (BVH, labelled) to DIR\n"
               "  --version              print the version\n"
               "export options (convert, compose, export):\n")
        << deliveryUsage();
    m_err.flush();
    return 1;
}

int Cli::run(const QStringList &arguments)
{
    QStringList args = arguments.mid(1);
    m_json = args.removeAll(QStringLiteral("--json")) > 0;
    if (args.contains(QStringLiteral("--version"))) {
        m_out << "motionsketch-cli " << QCoreApplication::applicationVersion() << Qt::endl;
        return 0;
    }
    if (args.isEmpty() || args.front() == u"--help" || args.front() == u"-h" ||
        args.front() == u"help") {
        usage();
        return args.isEmpty() ? 1 : 0;
    }
    const QString verb = args.takeFirst();
    if (verb == u"info")
        return info(args);
    if (verb == u"convert")
        return convert(args);
    if (verb == u"index")
        return index(args);
    if (verb == u"search")
        return search(args);
    if (verb == u"recognize" || verb == u"recognise")
        return recognize(args);
    if (verb == u"compose")
        return compose(args);
    if (verb == u"export")
        return exportProject(args);
    if (verb == u"demo-library")
        return demoLibrary(args);
    return fail(
        QCoreApplication::translate("Cli", "unknown command \"%1\" (see --help)").arg(verb));
}

} // namespace ms
