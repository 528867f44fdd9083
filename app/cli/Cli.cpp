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

int Cli::usage(bool asked)
{
    // Asked for, the usage is the answer (stdout, success: what help2man and pagers read);
    // given for a missing command, it is an error.
    QTextStream &to = asked ? m_out : m_err;
    to << QCoreApplication::translate(
              "Cli",
              "usage: motionsketch-cli [--json] COMMAND ...\n"
              "\n"
              "commands:\n"
              "  info FILE              skeleton, frames, frame rate, humanoid mapping\n"
              "  convert IN OUT [--take N] [export options]\n"
              "                         convert between motion formats (BVH, FBX, GLB)\n"
              "  index --db DIR [--catalog FILE] [--label-pattern RE] [--threads N]\n"
              "                         scan DIR for motions, build or update its index\n"
              "  search --db DIR --sketch FILE [search options]\n"
              "                         rank clips for each segment of a sketch\n"
              "  search --db DIR --example FILE --frames a,b,c [search options]\n"
              "                         rank clips by example poses\n"
              "  recognize --sketch FILE [--db DIR]\n"
              "                         stick figures and 3D readings per keyframe\n"
              "  compose --db DIR --sketch FILE --out OUT.(bvh|fbx|glb) [compose options]\n"
              "                         a new motion from the sketch: a clip per segment,\n"
              "                         blended one into the next\n"
              "  export PROJECT.msproj --out OUT [export options]\n"
              "                         a saved project's composition as edited, with its\n"
              "                         character and export options\n"
              "  demo-library DIR       write the built-in demo motions (BVH, labelled) to DIR\n"
              "\n"
              "options:\n"
              "  --json                 answer in JSON on stdout\n"
              "  --version              print the version\n"
              "  --help                 print this help\n"
              "\n"
              "search options:\n"
              "  --top K                clips ranked per segment (default 10)\n"
              "  --spans N              matching spans listed per clip (default 1)\n"
              "  --exclude PATH         leave a database file out (may be repeated)\n"
              "  --catalog FILE         the index to use, if not the folder's own\n"
              "\n"
              "compose options (and --top, default 5, --exclude, --catalog):\n"
              "  --transition-weight W  how much smooth junctions count against search\n"
              "                         cost (default 1)\n"
              "  --margin SECONDS       matched spans widened by this for blending\n"
              "                         (default 0.5)\n"
              "  --whole-actions on|off\n"
              "                         widen each clip further, up to a second, to where a\n"
              "                         step or gesture begins and ends (default on)\n"
              "  --follow-drawing F     bend each keyframe's pose towards its drawing, from\n"
              "                         0 (as captured) to 1 (default)\n"
              "  --follow-timing on|off\n"
              "                         play the keyframes at their sketched times (default\n"
              "                         on)\n"
              "  --project OUT.msproj   also save the composition as a project\n"
              "\n"
              "export options (convert, compose, export):\n")
       << deliveryUsage();
    to.flush();
    return asked ? 0 : 1;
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
        args.front() == u"help")
        return usage(!args.isEmpty());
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
