#include "gui/SketchSearch.h"

#include "database/MotionDatabase.h"
#include "sketch/SketchQuery.h"

namespace ms {

namespace {

// Long enough to let a quick second stroke arrive first, short enough to feel immediate.
constexpr int kDebounceMs = 250;

} // namespace

SketchSearch::SketchSearch(QObject *parent) : QObject(parent)
{
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(kDebounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &SketchSearch::searchNow);
    connect(&m_search, &LiveSearch::finished, this,
            [this](int ticket, const std::vector<SearchResult> &results) {
                if (ticket == m_search.latestTicket())
                    emit resultsReady(results);
            });
}

SketchSearch::~SketchSearch() = default;

void SketchSearch::setDatabase(std::shared_ptr<const MotionDatabase> database)
{
    m_database = std::move(database);
    m_lifter = m_database ? std::make_unique<PoseLifter>(*m_database) : nullptr;
    m_search.setDatabase(m_database);
    searchNow();
}

void SketchSearch::sketchChanged(const Sketch &sketch)
{
    m_sketch = sketch;
    m_debounce.start();
}

void SketchSearch::searchNow()
{
    m_debounce.stop();
    if (!m_database || !m_lifter) {
        emit message(tr("Open a motion database to search (File ▸ Open Database)"));
        return;
    }
    if (m_sketch.pointCount() == 0) {
        m_search.cancel();
        emit resultsReady({});
        emit message(tr("Draw a stick figure to search"));
        return;
    }
    std::vector<KeyframeReading> readings;
    const Result<std::vector<Query>> queries =
        SketchQuery::queries(m_sketch, *m_lifter, {}, &readings);
    QStringList problems;
    for (size_t k = 0; k < readings.size(); ++k)
        if (readings[k].hypotheses.empty() && !m_sketch.keyframes[k].strokes.empty())
            problems << tr("keyframe %1: %2").arg(k + 1).arg(readings[k].reason);
    if (!queries) {
        m_search.cancel();
        emit resultsReady({});
        emit message(problems.isEmpty() ? queries.error() : problems.join(u"; "_qs));
        return;
    }
    emit message(problems.join(u"; "_qs));
    SearchOptions options;
    options.top = m_top;
    m_search.submit(queries->front(), options);
}

} // namespace ms
