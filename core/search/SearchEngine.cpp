#include "search/SearchEngine.h"

#include "database/MotionDatabase.h"

#include <QJsonArray>
#include <QThreadPool>
#include <QtConcurrent>

#include <algorithm>
#include <atomic>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

namespace ms {

namespace {

// Rows of distances computed in one pass: a few hundred keyframes stay in the L1/L2 cache
// between computing them and matching them.
constexpr int kRunRows = 512;

// The search's own pools, one per thread count, kept between searches: starting threads for
// every search costs about a millisecond, a fifth of a search over a million keyframes. Not
// the global pool, whose threads run the searches themselves (LiveSearch) and would wait on
// their own blocks.
QThreadPool *poolOf(int threads)
{
    static std::mutex mutex;
    static std::map<int, std::unique_ptr<QThreadPool>> pools;
    const std::lock_guard lock(mutex);
    std::unique_ptr<QThreadPool> &pool = pools[threads];
    if (!pool) {
        pool = std::make_unique<QThreadPool>();
        pool->setMaxThreadCount(threads);
    }
    return pool.get();
}

bool cheaper(const SearchResult &a, const SearchResult &b)
{
    if (a.cost != b.cost)
        return a.cost < b.cost;
    return a.motion != b.motion ? a.motion < b.motion : a.startFrame < b.startFrame;
}

} // namespace

std::vector<SearchResult> SearchEngine::search(const MotionDatabase &db, const Query &query,
                                               const SearchOptions &options,
                                               const std::atomic<bool> *cancel)
{
    const Matcher matcher(query, db.normalizer(), options.costs, options.kernel);
    const int wanted = std::max(1, options.top);
    // The blocks keep as many as the rescoring looks at; the wanted top are taken after it.
    const int top = query.rescore ? std::max(wanted, Query::kRescoreDepth) : wanted;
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
    auto offer = [&](SearchResult r, std::vector<SearchResult> &best) {
        if (int(best.size()) == top && !cheaper(r, best.back()))
            return false;
        best.insert(std::upper_bound(best.begin(), best.end(), r, cheaper), std::move(r));
        if (int(best.size()) > top)
            best.pop_back();
        if (int(best.size()) == top)
            lowerKthBest(best.back().cost);
        return true;
    };
    // The best span of motion i, then (spansPerMotion > 1) the best of the keyframes before
    // and after each span found, so that a long take offers each place the query happens.
    auto addSpans = [&](int i, std::vector<SearchResult> &best) {
        const KeyframeSpan &span = db.keyframeSpan(i);
        const int *frames = db.keyframeFrames(span.first);
        std::vector<std::pair<int, int>> ranges{{0, span.count}}; // keyframes [begin, end)
        for (int found = 0; found < std::max(1, options.spansPerMotion) && !ranges.empty();
             ++found) {
            SearchResult cheapest;
            cheapest.cost = std::numeric_limits<double>::infinity();
            int from = -1, first = 0, last = 0;
            for (int k = 0; k < int(ranges.size()); ++k) {
                const auto [begin, end] = ranges[k];
                const Match match = matcher.match(db.keyframeFeatures(span.first + begin),
                                                  frames + begin, end - begin, span.fps);
                if (match.first < 0 || match.cost >= cheapest.cost)
                    continue;
                cheapest = {
                    i, match.cost, frames[begin + match.first], frames[begin + match.last], {}};
                for (int q = 0; q < int(match.keyframeOfQuery.size()); ++q)
                    if (match.keyframeOfQuery[q] >= 0)
                        cheapest.matches.emplace_back(q, frames[begin + match.keyframeOfQuery[q]]);
                from = k;
                first = begin + match.first;
                last = begin + match.last;
            }
            if (from < 0) {
                // Nothing matched at all (every query keyframe skipped): one result, no span.
                if (found == 0)
                    offer({i, matcher.queryLength() * options.costs.skipQuery, 0, 0, {}}, best);
                return;
            }
            if (!offer(std::move(cheapest), best))
                return;
            const auto [begin, end] = ranges[from];
            ranges.erase(ranges.begin() + from);
            if (first > begin)
                ranges.emplace_back(begin, first);
            if (end > last + 1)
                ranges.emplace_back(last + 1, end);
        }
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
                if (int(best.size()) == top && !cheaper({i, cost.cost, 0, 0, {}}, best.back()))
                    continue;
                // Only motions that enter the list pay for recovering their matched keyframes,
                // and for looking for further spans elsewhere in the clip.
                addSpans(i, best);
            }
            start = end;
        }
        return best;
    };
    QList<std::vector<SearchResult>> parts;
    if (threads == 1) {
        // A small database: on the calling thread, no thread to start or wake.
        for (const std::pair<int, int> &block : blocks)
            parts.append(scoreBlock(block));
    } else {
        parts = QtConcurrent::blockingMapped<QList<std::vector<SearchResult>>>(poolOf(threads),
                                                                               blocks, scoreBlock);
    }
    if (cancel && cancel->load())
        return {};
    std::vector<SearchResult> all;
    for (const std::vector<SearchResult> &part : parts)
        all.insert(all.end(), part.begin(), part.end());
    std::sort(all.begin(), all.end(), cheaper);
    if (int(all.size()) > top)
        all.resize(top);
    if (query.rescore) {
        // Only the best kRescoreDepth are looked at again; any asked for beyond them (a
        // benchmark's whole ranking) follow in their order.
        const auto depth =
            all.begin() + std::min<ptrdiff_t>(ptrdiff_t(all.size()), Query::kRescoreDepth);
        std::vector<SearchResult> head(std::make_move_iterator(all.begin()),
                                       std::make_move_iterator(depth));
        query.rescore(db, head);
        std::sort(head.begin(), head.end(), cheaper);
        std::move(head.begin(), head.end(), all.begin());
        if (int(all.size()) > wanted)
            all.resize(wanted);
    }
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
        if (r.trailCost >= 0)
            o[u"trail_cost"_qs] = r.trailCost;
        list.append(o);
    }
    return list;
}

} // namespace ms
