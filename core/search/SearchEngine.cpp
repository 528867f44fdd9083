#include "search/SearchEngine.h"

#include "database/MotionDatabase.h"

#include <QJsonArray>
#include <QThreadPool>
#include <QtConcurrent>

#include <algorithm>
#include <limits>

namespace ms {

namespace {

bool cheaper(const SearchResult &a, const SearchResult &b)
{
    return a.cost < b.cost || (a.cost == b.cost && a.motion < b.motion);
}

} // namespace

std::vector<SearchResult> SearchEngine::search(const MotionDatabase &db, const Query &query,
                                               const SearchOptions &options,
                                               const std::atomic<bool> *cancel)
{
    const Matcher matcher(query, db.normalizer(), options.costs);
    const int top = std::max(1, options.top);
    const int motions = db.motionCount();
    // Blocks of motions, a few per core so that the cores finish together.
    // A small database is searched faster than threads start: below ~50k keyframes one core.
    const int threads =
        options.threads > 0
            ? options.threads
            : std::max(1, std::min(QThread::idealThreadCount(), db.keyframeCount() / 50000 + 1));
    const int blockSize = std::max(64, motions / (8 * threads) + 1);
    std::vector<std::pair<int, int>> blocks;
    for (int start = 0; start < motions; start += blockSize)
        blocks.emplace_back(start, std::min(motions, start + blockSize));

    auto scoreBlock = [&](const std::pair<int, int> &block) {
        std::vector<SearchResult> best;
        if (cancel && cancel->load())
            return best;
        for (int i = block.first; i < block.second; ++i) {
            const DatabaseMotion &m = db.motion(i);
            if (options.exclude.contains(m.path) || (options.accept && !options.accept(m)))
                continue;
            // Once the block has its top K, motions that cannot beat the K-th are only bounded.
            const double threshold = int(best.size()) == top
                                         ? best.back().cost
                                         : std::numeric_limits<double>::infinity();
            const float *features = db.keyframeFeatures(m.firstKeyframe);
            const int n = int(m.keyframes.size());
            const Match cost =
                matcher.match(features, m.keyframes.data(), n, m.fps, threshold, false);
            if (cost.pruned)
                continue;
            SearchResult r;
            r.motion = i;
            r.cost = cost.cost;
            if (int(best.size()) == top && !cheaper(r, best.back()))
                continue;
            // Only motions that enter the list pay for recovering their matched keyframes.
            const Match match = matcher.match(features, m.keyframes.data(), n, m.fps);
            if (match.first >= 0) {
                r.startFrame = m.keyframes[match.first];
                r.endFrame = m.keyframes[match.last];
            }
            for (int q = 0; q < int(match.keyframeOfQuery.size()); ++q)
                if (match.keyframeOfQuery[q] >= 0)
                    r.matches.emplace_back(q, m.keyframes[match.keyframeOfQuery[q]]);
            best.insert(std::upper_bound(best.begin(), best.end(), r, cheaper), std::move(r));
            if (int(best.size()) > top)
                best.pop_back();
        }
        return best;
    };
    QThreadPool pool;
    pool.setMaxThreadCount(threads);
    const QList<std::vector<SearchResult>> parts =
        QtConcurrent::blockingMapped<QList<std::vector<SearchResult>>>(&pool, blocks, scoreBlock);
    if (cancel && cancel->load())
        return {};
    std::vector<SearchResult> all;
    for (const std::vector<SearchResult> &part : parts)
        all.insert(all.end(), part.begin(), part.end());
    std::sort(all.begin(), all.end(), cheaper);
    if (int(all.size()) > top)
        all.resize(top);
    return all;
}

QJsonArray SearchEngine::toJson(const MotionDatabase &db, const std::vector<SearchResult> &results)
{
    QJsonArray list;
    int rank = 1;
    for (const SearchResult &r : results) {
        const DatabaseMotion &m = db.motion(r.motion);
        QJsonArray matches;
        for (const auto &[q, frame] : r.matches)
            matches.append(QJsonObject{{u"query"_qs, q}, {u"frame"_qs, frame}});
        QJsonObject o{{u"rank"_qs, rank++},          {u"path"_qs, m.path},
                      {u"cost"_qs, r.cost},          {u"start_frame"_qs, r.startFrame},
                      {u"end_frame"_qs, r.endFrame}, {u"fps"_qs, m.fps},
                      {u"matches"_qs, matches}};
        if (!m.label.isEmpty())
            o[u"label"_qs] = m.label;
        if (m.take > 0)
            o[u"take"_qs] = m.take;
        list.append(o);
    }
    return list;
}

} // namespace ms
