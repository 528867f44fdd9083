#include "search/SearchEngine.h"

#include "database/MotionDatabase.h"

#include <QJsonArray>
#include <QThreadPool>
#include <QtConcurrent>

#include <algorithm>
#include <atomic>
#include <limits>

namespace ms {

namespace {

// Rows of distances computed in one pass: a few hundred keyframes stay in the L1/L2 cache
// between computing them and matching them.
constexpr int kRunRows = 512;

bool cheaper(const SearchResult &a, const SearchResult &b)
{
    return a.cost < b.cost || (a.cost == b.cost && a.motion < b.motion);
}

} // namespace

std::vector<SearchResult> SearchEngine::search(const MotionDatabase &db, const Query &query,
                                               const SearchOptions &options,
                                               const std::atomic<bool> *cancel)
{
    const Matcher matcher(query, db.normalizer(), options.costs, options.kernel);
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

    const bool filtered = !options.exclude.isEmpty() || options.accept;
    auto scored = [&](int motion) {
        if (!filtered)
            return true;
        const DatabaseMotion &m = db.motion(motion);
        return !options.exclude.contains(m.path) && (!options.accept || options.accept(m));
    };
    // The cheapest K-th cost any block has found: the global top K can only be cheaper, so
    // every block prunes against it, not only against its own list.
    std::atomic<double> kthBest{std::numeric_limits<double>::infinity()};
    auto lowerKthBest = [&](double cost) {
        double current = kthBest.load(std::memory_order_relaxed);
        while (cost < current && !kthBest.compare_exchange_weak(current, cost))
            ;
    };
    auto scoreBlock = [&](const std::pair<int, int> &block) {
        std::vector<SearchResult> best;
        std::vector<float> distances;
        Matcher::Scratch scratch;
        for (int start = block.first; start < block.second;) {
            if (cancel && cancel->load())
                return std::vector<SearchResult>{};
            if (!scored(start)) {
                ++start;
                continue;
            }
            // A run of scored motions whose keyframe rows follow each other: their distances
            // are computed in one pass, then each motion is matched on its slice.
            const int firstRow = db.keyframeSpan(start).first;
            int end = start, rows = 0;
            while (end < block.second) {
                const KeyframeSpan &span = db.keyframeSpan(end);
                if (span.first != firstRow + rows || (rows > 0 && rows + span.count > kRunRows) ||
                    !scored(end))
                    break;
                rows += span.count;
                ++end;
            }
            distances.resize(size_t(matcher.queryLength()) * size_t(std::max(1, rows)));
            matcher.distances(db.keyframeFeatures(firstRow), rows, distances.data(), size_t(rows),
                              scratch);
            for (int i = start; i < end; ++i) {
                const KeyframeSpan &span = db.keyframeSpan(i);
                // Once the block (or any other) has its top K, motions that cannot beat the
                // K-th are only bounded.
                const double threshold =
                    std::min(int(best.size()) == top ? best.back().cost
                                                     : std::numeric_limits<double>::infinity(),
                             kthBest.load(std::memory_order_relaxed));
                const int *frames = db.keyframeFrames(span.first);
                const Match cost =
                    matcher.matchDistances(distances.data() + (span.first - firstRow), size_t(rows),
                                           frames, span.count, span.fps, threshold, false, scratch);
                if (cost.pruned)
                    continue;
                SearchResult r;
                r.motion = i;
                r.cost = cost.cost;
                if (int(best.size()) == top && !cheaper(r, best.back()))
                    continue;
                // Only motions that enter the list pay for recovering their matched keyframes.
                const Match match =
                    matcher.match(db.keyframeFeatures(span.first), frames, span.count, span.fps);
                if (match.first >= 0) {
                    r.startFrame = frames[match.first];
                    r.endFrame = frames[match.last];
                }
                for (int q = 0; q < int(match.keyframeOfQuery.size()); ++q)
                    if (match.keyframeOfQuery[q] >= 0)
                        r.matches.emplace_back(q, frames[match.keyframeOfQuery[q]]);
                best.insert(std::upper_bound(best.begin(), best.end(), r, cheaper), std::move(r));
                if (int(best.size()) > top)
                    best.pop_back();
                if (int(best.size()) == top)
                    lowerKthBest(best.back().cost);
            }
            start = end;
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
