// Retrieval quality by example on the labelled Bandai Namco data (leave-one-out): the query is
// three keyframes of a clip (at 20/50/80% of its keyframes, true 3D poses), searched within
// the clip's dataset with the clip excluded. Prints precision@1/5/10 and mean average
// precision per class and overall, with strict and merged labels, for the DP and for
// order-free matching, uniform weights and no timing cost on the same queries.

#include "BenchData.h"
#include "Retrieval.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "io/MotionFile.h"
#include "search/SearchEngine.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMap>
#include <QTemporaryDir>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

using namespace ms;

namespace {

struct Scores : RankingScores
{
    void print(const QString &name) const
    {
        const double n = std::max(1, queries);
        std::printf("| %-28s | %4d | %5.3f | %5.3f | %5.3f | %5.3f |\n", qPrintable(name), queries,
                    p1 / n, p5 / n, p10 / n, ap / n);
    }
};

void header(const char *title)
{
    std::printf("\n%s\n\n| %-28s | %4s | %5s | %5s | %5s | %5s "
                "|\n|%s|------|-------|-------|-------|-------|\n",
                title, "class", "n", "P@1", "P@5", "P@10", "mAP", std::string(30, '-').c_str());
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    // Keyframe parameters to try: bench_retrieval [DATA_DIR] [MIN_SPACING MAX_SPACING SMOOTHING]
    const QString folder = benchDataRoot(std::min(argc, 2), argv) + u"/bandai-namco"_qs;
    QTemporaryDir dir;
    IndexOptions index;
    if (argc == 5) {
        index.keyframes.minSpacing = std::atof(argv[2]);
        index.keyframes.maxSpacing = std::atof(argv[3]);
        index.keyframes.smoothingSeconds = std::atof(argv[4]);
    }
    index.catalogPath = dir.filePath(u"catalog.sqlite"_qs);
    index.labelPattern = u"^dataset-\\d+_(?<label>[^_]+)_"_qs;
    const Result<IndexSummary> indexed = MotionIndexer::index(folder, index);
    if (!indexed) {
        std::fprintf(stderr, "bench_retrieval: %s\n", qPrintable(indexed.error()));
        return 1;
    }
    const Result<MotionDatabase> db = MotionDatabase::open(folder, index.catalogPath);
    if (!db || db->motionCount() == 0) {
        std::fprintf(stderr, "bench_retrieval: no Bandai Namco data under %s\n",
                     qPrintable(folder));
        return 1;
    }
    auto datasetOf = [](const DatabaseMotion &m) {
        return m.path.contains(u"dataset-1_"_qs) ? 1 : 2;
    };

    struct Variant
    {
        const char *name;
        MatchCosts costs;
    };
    std::vector<Variant> variants(4);
    variants[0].name = "DP (default costs)";
    variants[1].name = "order-free";
    variants[1].costs.ordered = false;
    variants[2].name = "DP, uniform weights";
    variants[2].costs.varianceWeights = false;
    variants[3].name = "DP, no timing cost";
    variants[3].costs.timing = 0;
    // MOTIONSKETCH_SWEEP=1 adds the cost settings the defaults were chosen from.
    if (qEnvironmentVariableIntValue("MOTIONSKETCH_SWEEP")) {
        const MatchCosts base;
        auto add = [&](const char *name, auto change) {
            Variant v{name, base};
            change(v.costs);
            variants.push_back(v);
        };
        add("timing 0.05", [](MatchCosts &c) { c.timing = 0.05; });
        add("timing 0.2", [](MatchCosts &c) { c.timing = 0.2; });
        add("timing 0.4", [](MatchCosts &c) { c.timing = 0.4; });
        add("skip keyframe 0", [](MatchCosts &c) { c.skipKeyframe = 0; });
        add("skip keyframe 0.05", [](MatchCosts &c) { c.skipKeyframe = 0.05; });
        add("weight floor 0.25", [](MatchCosts &c) { c.weightFloor = 0.25; });
        add("weight floor 1", [](MatchCosts &c) { c.weightFloor = 1; });
        add("skip query 0.5", [](MatchCosts &c) { c.skipQuery = 0.5; });
    }

    // 15 queries per class and dataset, spread over the class's clips; classes with a single
    // clip (dataset 1's kick, dance-short, respond: long takes) have nothing to retrieve.
    std::vector<int> queries;
    QMap<QPair<int, QString>, std::vector<int>> byClass;
    for (int i = 0; i < db->motionCount(); ++i)
        byClass[{datasetOf(db->motion(i)), db->motion(i).label}].push_back(i);
    for (const std::vector<int> &members : byClass)
        if (members.size() > 1)
            for (int k = 0; k < 15 && k < int(members.size()); ++k)
                queries.push_back(
                    members[size_t(k) * members.size() / std::min<size_t>(15, members.size())]);

    std::printf("Keyframes: spacing %.2f-%.2f s, smoothing %.3f s: %.2f per motion\n",
                index.keyframes.minSpacing, index.keyframes.maxSpacing,
                index.keyframes.smoothingSeconds, indexed->keyframesPerMotion());
    std::printf("Retrieval by example: %d motions, %lld queries (3 keyframes at 20/50/80%%, source "
                "excluded, "
                "searched within its dataset)\n",
                db->motionCount(), qlonglong(queries.size()));
    for (const Variant &variant : variants) {
        QMap<QString, Scores> strict, loose;
        Scores all[3], allMerged[3];
        std::vector<double> times;
        for (int qi : queries) {
            const DatabaseMotion &source = db->motion(qi);
            const Result<Motion> motion = MotionFile::loadFirst(db->folder() + u'/' + source.path);
            if (!motion)
                continue;
            const int n = int(source.keyframes.size());
            const std::vector<int> frames = {source.keyframes[n * 20 / 100],
                                             source.keyframes[n * 50 / 100],
                                             source.keyframes[std::min(n - 1, n * 80 / 100)]};
            const Result<Query> query = Query::fromMotion(*motion, frames);
            if (!query)
                continue;
            SearchOptions options;
            options.costs = variant.costs;
            options.exclude = {source.path};
            const int dataset = datasetOf(source);
            options.accept = [&](const DatabaseMotion &m) { return datasetOf(m) == dataset; };
            options.top = db->motionCount();
            QElapsedTimer timer;
            timer.start();
            const std::vector<SearchResult> results = SearchEngine::search(*db, *query, options);
            times.push_back(timer.nsecsElapsed() * 1e-6);
            std::vector<bool> same, sameMerged;
            for (const SearchResult &r : results) {
                same.push_back(db->motion(r.motion).label == source.label);
                sameMerged.push_back(mergedLabel(db->motion(r.motion).label) ==
                                     mergedLabel(source.label));
            }
            const QString cls = QStringLiteral("%1 %2").arg(dataset).arg(source.label);
            strict[cls].add(same);
            loose[QStringLiteral("%1 %2").arg(dataset).arg(mergedLabel(source.label))].add(
                sameMerged);
            for (int d : {0, dataset}) {
                all[d].add(same);
                allMerged[d].add(sameMerged);
            }
        }
        std::sort(times.begin(), times.end());
        header(qPrintable(QStringLiteral("### %1 (median query %2 ms)")
                              .arg(QString::fromLatin1(variant.name))
                              .arg(times.empty() ? 0.0 : times[times.size() / 2], 0, 'f', 2)));
        if (&variant == &variants.front())
            for (auto it = strict.cbegin(); it != strict.cend(); ++it)
                it.value().print(it.key());
        all[1].print(u"dataset 1, strict labels"_qs);
        all[2].print(u"dataset 2, strict labels"_qs);
        all[0].print(u"all, strict labels"_qs);
        allMerged[1].print(u"dataset 1, merged labels"_qs);
        allMerged[2].print(u"dataset 2, merged labels"_qs);
        allMerged[0].print(u"all, merged labels"_qs);
    }
    return 0;
}
