#include "gui/SketchSearch.h"

#include "database/MotionDatabase.h"
#include "sketch/SketchQuery.h"

#include <QScopeGuard>

#include <algorithm>
#include <utility>

namespace ms {

// What was read of a sketch, on a worker thread: its queries and each keyframe's figure.
struct SketchSearch::Reading
{
    Result<std::vector<Query>> queries = Result<std::vector<Query>>::failure({});
    std::vector<KeyframeReading> keyframes;
};

SketchSearch::SketchSearch(QObject *parent) : QObject(parent) {}

LiveSearch *SketchSearch::searchOf(size_t segment)
{
    while (m_searches.size() <= segment) {
        auto search = std::make_unique<LiveSearch>();
        search->setDatabase(m_database);
        LiveSearch *raw = search.get();
        const int index = int(m_searches.size());
        connect(raw, &LiveSearch::finished, this,
                [this, index](int, const std::vector<SearchResult> &results) {
                    emit resultsReady(index, results);
                });
        m_searches.push_back(std::move(search));
    }
    return m_searches[segment].get();
}

void SketchSearch::setSegments(const std::vector<std::vector<int>> &segments)
{
    if (segments == m_segments)
        return;
    m_segments = segments;
    for (size_t s = m_segments.size(); s < m_searches.size(); ++s)
        m_searches[s]->cancel();
    emit segmentsChanged();
}

SketchSearch::~SketchSearch() = default;

void SketchSearch::setDatabase(std::shared_ptr<const MotionDatabase> database)
{
    m_database = std::move(database);
    m_lifter = m_database ? std::make_shared<const PoseLifter>(*m_database) : nullptr;
    // A reading still running was made with the old lifter, and so were the readings kept.
    m_reading.cancel();
    m_read = std::make_shared<const EarlierReadings>();
    for (const std::unique_ptr<LiveSearch> &search : m_searches)
        search->setDatabase(m_database);
    searchNow();
}

void SketchSearch::sketchChanged(const Sketch &sketch)
{
    // The route on the floor is no query: moving it or its pins searches nothing again.
    const bool sameQueries = !m_segments.empty() && SketchQuery::sameQueries(sketch, m_sketch);
    m_sketch = sketch;
    if (sameQueries)
        return;
    // Read at once, unless a reading is under way: then once it is in, so that a drag that
    // changes the sketch on every mouse move is read as fast as readings come, never queued.
    if (m_reading.isRunning())
        m_changedWhileReading = true;
    else
        searchNow();
}

void SketchSearch::searchNow()
{
    m_changedWhileReading = false;
    if (!m_database || !m_lifter) {
        m_reading.cancel();
        emit message(tr("Open a motion database to search (File ▸ Open Database)"));
        return;
    }
    setSegments(m_sketch.effectiveSegments());
    auto clear = [this] {
        for (size_t s = 0; s < m_segments.size(); ++s) {
            searchOf(s)->cancel();
            emit resultsReady(int(s), {});
        }
    };
    if (m_sketch.pointCount() == 0 &&
        std::none_of(m_sketch.keyframes.begin(), m_sketch.keyframes.end(),
                     [](const SketchKeyframe &k) { return k.joints.has_value(); })) {
        m_reading.cancel();
        clear();
        emit message(tr("Draw a stick figure to search"));
        return;
    }
    // Keyframes drawn as they were when last read keep their readings.
    m_reading.run(
        [lifter = m_lifter, sketch = m_sketch, earlier = m_read](const std::atomic<bool> &) {
            auto r = std::make_shared<Reading>();
            r->queries = SketchQuery::queries(sketch, *lifter, {}, &r->keyframes, earlier.get());
            return r;
        },
        [this, clear, sketch = m_sketch](const std::shared_ptr<Reading> &r) {
            // Whatever changed meanwhile, even in answer to what this reading says, is read
            // next.
            const auto readAgain = qScopeGuard([this] {
                if (m_changedWhileReading)
                    QMetaObject::invokeMethod(this, &SketchSearch::searchNow, Qt::QueuedConnection);
            });
            const auto made = std::make_shared<const EarlierReadings>(
                EarlierReadings{sketch, std::move(r->keyframes)});
            m_read = made;
            const std::vector<KeyframeReading> &read = made->readings;
            emit readingsChanged();
            QStringList problems;
            for (size_t k = 0; k < read.size(); ++k)
                if (read[k].hypotheses.empty() && !sketch.keyframes[k].strokes.empty())
                    problems << tr("keyframe %1: %2").arg(k + 1).arg(read[k].reason);
            if (!r->queries) {
                clear();
                emit message(problems.isEmpty() ? r->queries.error() : problems.join(u"; "_qs));
                return;
            }
            emit message(problems.join(u"; "_qs));
            m_keyTimes.clear();
            m_drawings.clear();
            for (const Query &query : *r->queries) {
                m_keyTimes.push_back(query.times());
                m_drawings.push_back(query.drawings());
            }
            m_readKeyframes = SketchQuery::readKeyframes(sketch, read);
            SearchOptions options;
            options.top = m_top;
            for (size_t s = 0; s < r->queries->size(); ++s)
                searchOf(s)->submit((*r->queries)[s], options);
        });
}

} // namespace ms
