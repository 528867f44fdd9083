#include "cli/Cli.h"

#include "database/LabelSuggestion.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"

#include <QCoreApplication>
#include <QElapsedTimer>

namespace ms {

int Cli::index(const QStringList &arguments)
{
    QStringList args = arguments;
    IndexOptions options;
    QString folder, threads;
    if (!takeOption(args, u"--db"_qs, folder) ||
        !takeOption(args, u"--catalog"_qs, options.catalogPath) ||
        !takeOption(args, u"--label-pattern"_qs, options.labelPattern) ||
        !takeOption(args, u"--threads"_qs, threads))
        return fail(QCoreApplication::translate("Cli", "%1 needs a value").arg(args.last()));
    if (folder.isEmpty() || !args.isEmpty())
        return fail(QCoreApplication::translate(
            "Cli", "usage: index --db DIR [--catalog FILE] [--label-pattern RE] "
                   "[--threads N]"));
    options.threads = threads.toInt();

    int lastPercent = -1;
    auto progress = [&](const IndexProgress &p) {
        const int percent = p.total ? 100 * p.done / p.total : 100;
        if (percent / 5 != lastPercent / 5 || p.done == p.total) {
            err() << QCoreApplication::translate("Cli", "indexing %1/%2 (%3%) %4")
                         .arg(p.done)
                         .arg(p.total)
                         .arg(percent)
                         .arg(p.current)
                  << Qt::endl;
            lastPercent = percent;
        }
    };
    const Result<IndexSummary> summary = MotionIndexer::index(folder, options, progress);
    if (!summary)
        return fail(summary.error());
    QElapsedTimer openTimer;
    openTimer.start();
    const Result<MotionDatabase> opened = MotionDatabase::open(folder, summary->catalogPath);
    const double openSeconds = openTimer.nsecsElapsed() * 1e-9;
    if (!opened)
        return fail(opened.error());
    QJsonObject json = summary->toJson();
    json[u"open_seconds"_qs] = openSeconds;
    // A library with no labels at all: the pattern its file names suggest, as the window
    // would take it (the command line only says so; labels are the user's to choose here).
    const std::optional<QString> suggested =
        options.labelPattern.isEmpty() ? LabelSuggestion::forUnlabelled(*opened) : std::nullopt;
    if (suggested)
        json[u"suggested_label_pattern"_qs] = *suggested;
    if (this->json()) {
        printJson(json);
    } else {
        out() << QCoreApplication::translate(
                     "Cli", "%1 files (%2 read, %3 unchanged, %4 removed), %5 motions, "
                            "%6 keyframes (%7 per motion), %8 failed, %9 s\n")
                     .arg(summary->files)
                     .arg(summary->read)
                     .arg(summary->unchanged)
                     .arg(summary->removed)
                     .arg(summary->motions)
                     .arg(summary->keyframes)
                     .arg(summary->keyframesPerMotion(), 0, 'f', 1)
                     .arg(summary->failures.size())
                     .arg(summary->seconds, 0, 'f', 2);
        for (const auto &[path, reason] : summary->failures)
            out() << "  " << path << ": " << reason << "\n";
        out().flush();
    }
    if (suggested)
        err() << QCoreApplication::translate("Cli",
                                             "hint: no clip has a label; the file names suggest "
                                             "--label-pattern '%1'")
                     .arg(*suggested)
              << Qt::endl;
    return 0;
}

} // namespace ms
