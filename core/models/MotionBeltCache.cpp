#include "models/MotionBeltCache.h"

#include "database/MotionDatabase.h"

#include <QFutureWatcher>
#include <QPromise>
#include <QtConcurrent>

#include <algorithm>
#include <utility>

namespace ms {

namespace {

bool valid(const MotionDatabase &database, const MotionBeltCache::Entry &entry)
{
    return entry.motion >= 0 && entry.motion < database.motionCount();
}

MotionBelt placeholder(const MotionDatabase &database, const MotionBeltCache::Entry &entry)
{
    MotionBelt belt;
    if (valid(database, entry)) {
        const DatabaseMotion &clip = database.motion(entry.motion);
        belt.frameCount = clip.frames;
        belt.fps = clip.fps > 0 ? clip.fps : 30;
    }
    belt.spanStart = entry.spanStart;
    belt.spanEnd = entry.spanEnd;
    return belt;
}

MotionBelt built(const MotionDatabase &database, const MotionBeltCache::Entry &entry)
{
    MotionBelt belt = MotionBelt::ofDatabaseMotion(database, entry.motion);
    belt.spanStart = entry.spanStart;
    belt.spanEnd = entry.spanEnd;
    return belt;
}

} // namespace

MotionBeltCache::MotionBeltCache(QObject *parent) : QObject(parent) {}

MotionBeltCache::~MotionBeltCache()
{
    m_future.cancel();
}

void MotionBeltCache::reset(std::shared_ptr<const MotionDatabase> database,
                            std::vector<Entry> entries)
{
    stop();
    m_database = std::move(database);
    m_entries = m_database ? std::move(entries) : std::vector<Entry>();
    m_belts.clear();
    m_belts.reserve(m_entries.size());
    for (const Entry &entry : m_entries)
        m_belts.push_back(QVariant::fromValue(placeholder(*m_database, entry)));
    m_ready.assign(m_entries.size(), false);
    m_asked.assign(m_entries.size(), false);
    m_queue.clear();
}

void MotionBeltCache::stop()
{
    if (m_watcher) {
        // Its queued results go with it; the worker stops at its next belt.
        m_watcher->disconnect(this);
        m_future.cancel();
        m_watcher->deleteLater();
        m_watcher = nullptr;
    }
    m_future = {};
    m_building.clear();
}

void MotionBeltCache::request(int i) const
{
    if (m_asked[size_t(i)] || !m_database->hasPoses())
        return;
    m_asked[size_t(i)] = true;
    m_queue.push_back(i);
    if (m_buildPosted || m_watcher)
        return; // the running build starts the next one when it ends
    m_buildPosted = true;
    // Later, so that the rows one paint asks for go to one build. Asking is const (data());
    // the building is the cache's own business.
    QMetaObject::invokeMethod(const_cast<MotionBeltCache *>(this), &MotionBeltCache::build,
                              Qt::QueuedConnection);
}

void MotionBeltCache::build()
{
    m_buildPosted = false;
    if (m_watcher || m_queue.empty())
        return;
    m_building = std::exchange(m_queue, {});
    std::vector<Entry> entries;
    entries.reserve(m_building.size());
    for (const int i : m_building)
        entries.push_back(m_entries[size_t(i)]);

    m_watcher = new QFutureWatcher<MotionBelt>(this);
    connect(m_watcher, &QFutureWatcherBase::resultsReadyAt, this, &MotionBeltCache::take);
    connect(m_watcher, &QFutureWatcherBase::finished, this, [this] {
        take(0, int(m_building.size()));
        // The future's own copies of the belts are not kept twice.
        stop();
        build();
    });
    m_future = QtConcurrent::run(
        [database = m_database, entries = std::move(entries)](QPromise<MotionBelt> &promise) {
            for (size_t k = 0; k < entries.size(); ++k) {
                if (promise.isCanceled())
                    return;
                promise.addResult(built(*database, entries[k]), int(k));
            }
        });
    m_watcher->setFuture(m_future);
}

void MotionBeltCache::take(int begin, int end)
{
    std::vector<int> taken;
    for (int k = begin; k < end && k < int(m_building.size()); ++k) {
        const int i = m_building[size_t(k)];
        if (m_ready[size_t(i)] || !m_future.isResultReadyAt(k))
            continue;
        m_belts[size_t(i)] = QVariant::fromValue(m_future.resultAt(k));
        m_ready[size_t(i)] = true;
        taken.push_back(i);
    }
    // One signal per run of neighbouring entries: the rows asked for are seldom all together.
    std::sort(taken.begin(), taken.end());
    for (size_t k = 0; k < taken.size();) {
        size_t last = k;
        while (last + 1 < taken.size() && taken[last + 1] == taken[last] + 1)
            ++last;
        emit ready(taken[k], taken[last]);
        k = last + 1;
    }
}

QVariant MotionBeltCache::belt(int i) const
{
    if (i < 0 || i >= size())
        return {};
    request(i);
    return m_belts[size_t(i)];
}

bool MotionBeltCache::isReady(int i) const
{
    return i >= 0 && i < size() && m_ready[size_t(i)];
}

MotionBelt MotionBeltCache::beltNow(int i) const
{
    if (isReady(i))
        return m_belts[size_t(i)].value<MotionBelt>();
    if (!m_database || i < 0 || i >= size() || !valid(*m_database, m_entries[size_t(i)]))
        return {};
    return built(*m_database, m_entries[size_t(i)]);
}

} // namespace ms
