#pragma once

#include "Result.h"
#include "database/MotionDatabase.h"

#include <QJsonObject>
#include <QSet>
#include <QStringList>
#include <QTextStream>

namespace ms {

class Motion;

// motionsketch-cli: one verb per command, JSON on stdout with --json, messages on stderr,
// exit status 0 on success and 1 on a user error with a one-line message (DESIGN.md).
class Cli
{
public:
    Cli();
    int run(const QStringList &arguments);

    // Each command gets its arguments after the verb.
    int info(const QStringList &args);
    int convert(const QStringList &args);
    int index(const QStringList &args);
    int search(const QStringList &args);
    int recognize(const QStringList &args);
    int compose(const QStringList &args);
    int exportProject(const QStringList &args);
    int demoLibrary(const QStringList &args);

    // Removes "--name value" from args into value; false when the value is missing.
    static bool takeOption(QStringList &args, const QString &name, QString &value);
    // Paths as the user gave them (absolute, or relative to where they are), as the database
    // names its motions: relative to its folder.
    static QSet<QString> databasePaths(const QString &folder, const QStringList &paths);
    // Says on stderr what would make a search's results not what the user thinks: an index
    // left unfinished (a stopped run), an --exclude that names no clip of the database.
    void warnAboutSearch(const MotionDatabase &database, const QSet<QString> &excluded);
    // Why a motion cannot be written to path (a format no exporter writes), or empty.
    static QString exportProblem(const QString &path);
    // The library at folder, through `catalog` when given, else its own catalog, brought up to
    // the one its keeper shipped first (ShippedCatalog) for a read-only share.
    static Result<MotionDatabase> openDatabase(const QString &folder, const QString &catalog);

    // What was written to outPath (the motion MotionFile::save says it wrote): the JSON's
    // frames, fps and joints beside `json`, or a line on stderr. Returns 0.
    int reportWritten(const QString &outPath, const Motion &written, QJsonObject json);

    // Helpers shared by the commands.
    int fail(const QString &message);
    void printJson(const QJsonObject &object);
    QTextStream &out() { return m_out; }
    QTextStream &err() { return m_err; }
    bool json() const { return m_json; }

private:
    int usage(bool asked);

    QTextStream m_out;
    QTextStream m_err;
    bool m_json = false;
};

} // namespace ms
