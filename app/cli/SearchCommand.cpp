#include "cli/Cli.h"
#include "cli/SketchInput.h"

#include "database/MotionDatabase.h"
#include "io/MotionFile.h"
#include "search/SearchEngine.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>

namespace ms {

int Cli::search(const QStringList &arguments)
{
    QStringList args = arguments;
    QString folder, catalog, example, framesText, topText, spansText, sketch;
    QStringList excluded;
    for (QString value; takeOption(args, u"--exclude"_qs, value) && !value.isEmpty(); value.clear())
        excluded << value;
    if (!takeOption(args, u"--db"_qs, folder) || !takeOption(args, u"--catalog"_qs, catalog) ||
        !takeOption(args, u"--example"_qs, example) ||
        !takeOption(args, u"--frames"_qs, framesText) || !takeOption(args, u"--top"_qs, topText) ||
        !takeOption(args, u"--sketch"_qs, sketch) || !takeOption(args, u"--spans"_qs, spansText))
        return fail(QCoreApplication::translate("Cli", "an option is missing its value"));
    const bool byExample = !example.isEmpty() || !framesText.isEmpty();
    if (folder.isEmpty() || !args.isEmpty() || byExample == !sketch.isEmpty() ||
        (byExample && (example.isEmpty() || framesText.isEmpty())))
        return fail(QCoreApplication::translate(
            "Cli", "usage: search --db DIR (--sketch FILE | --example FILE --frames a,b,c[/d,e]) "
                   "[--top K] [--spans N] [--exclude PATH] [--catalog FILE]"));
    SearchOptions options;
    bool ok = true;
    if (!topText.isEmpty() && ((options.top = topText.toInt(&ok)) < 1 || !ok))
        return fail(QCoreApplication::translate("Cli", "--top takes a positive number"));
    if (!spansText.isEmpty() && ((options.spansPerMotion = spansText.toInt(&ok)) < 1 || !ok))
        return fail(QCoreApplication::translate("Cli", "--spans takes a positive number"));
    // "10,40,80/120,150": each '/' starts another segment, searched as a query of its own.
    std::vector<std::vector<int>> segments;
    for (const QString &segment : byExample ? framesText.split(u'/') : QStringList()) {
        segments.emplace_back();
        for (const QString &f : segment.split(u',')) {
            segments.back().push_back(f.trimmed().toInt(&ok));
            if (!ok)
                return fail(QCoreApplication::translate(
                    "Cli", "--frames takes frame numbers like 10,40,80 (and / between segments)"));
        }
    }

    const Result<MotionDatabase> db = openDatabase(folder, catalog);
    if (!db)
        return fail(db.error());
    std::vector<Query> queries;
    if (byExample) {
        const Result<Motion> motion = MotionFile::loadFirst(example);
        if (!motion)
            return fail(motion.error());
        for (const std::vector<int> &frames : segments) {
            Result<Query> query = Query::fromMotion(*motion, frames);
            if (!query)
                return fail(QStringLiteral("%1: %2").arg(example, query.error()));
            queries.push_back(std::move(*query));
        }
    } else {
        Result<SketchInput> input = SketchInput::read(sketch, *db, err());
        if (!input)
            return fail(input.error());
        queries = std::move(input->queries);
        segments = std::move(input->segments);
    }
    options.exclude = databasePaths(db->folder(), excluded);
    warnAboutSearch(*db, options.exclude);

    QElapsedTimer timer;
    timer.start();
    QJsonArray segmentsJson;
    for (size_t k = 0; k < queries.size(); ++k) {
        QJsonArray keyframes;
        for (int f : segments[k])
            keyframes.append(f);
        segmentsJson.append(QJsonObject{
            {u"keyframes"_qs, keyframes},
            {u"results"_qs,
             SearchEngine::toJson(*db, SearchEngine::search(*db, queries[k], options))}});
    }
    const double elapsed = timer.nsecsElapsed() * 1e-6;
    if (json()) {
        printJson({{u"elapsed_ms"_qs, elapsed}, {u"segments"_qs, segmentsJson}});
        return 0;
    }
    for (qsizetype k = 0; k < segmentsJson.size(); ++k) {
        if (segmentsJson.size() > 1)
            out() << QCoreApplication::translate("Cli", "segment %1:\n").arg(k + 1);
        for (const QJsonValue &v : segmentsJson[k].toObject()[u"results"_qs].toArray()) {
            const QJsonObject r = v.toObject();
            // The trail cost only when trails were drawn: most queries have none.
            const QString trail =
                r.contains(u"trail_cost"_qs)
                    ? QStringLiteral("  trail %1").arg(r[u"trail_cost"_qs].toDouble(), 0, 'f', 3)
                    : QString();
            out() << QStringLiteral("%1. %2  cost %3%4  frames %5-%6%7\n")
                         .arg(r[u"rank"_qs].toInt(), 2)
                         .arg(r[u"path"_qs].toString())
                         .arg(r[u"cost"_qs].toDouble(), 0, 'f', 4)
                         .arg(trail)
                         .arg(r[u"start_frame"_qs].toInt())
                         .arg(r[u"end_frame"_qs].toInt())
                         .arg(r.contains(u"label"_qs) ? u"  ["_qs + r[u"label"_qs].toString() + u']'
                                                      : QString());
        }
    }
    out() << QCoreApplication::translate("Cli", "%1 motions searched in %2 ms\n")
                 .arg(db->motionCount())
                 .arg(elapsed, 0, 'f', 1);
    out().flush();
    return 0;
}

} // namespace ms
