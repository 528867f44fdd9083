#include "search/LiveSearch.h"

#include "database/MotionDatabase.h"

#include <QtConcurrent>

namespace ms {

LiveSearch::LiveSearch(QObject *parent) : QObject(parent)
{
    qRegisterMetaType<std::vector<SearchResult>>();
}

LiveSearch::~LiveSearch()
{
    cancel();
    for (Run &run : m_runs)
        run.watcher->waitForFinished();
}

void LiveSearch::setDatabase(std::shared_ptr<const MotionDatabase> database)
{
    cancel();
    m_database = std::move(database);
}

int LiveSearch::submit(const Query &query, const SearchOptions &options)
{
    cancel();
    Run run;
    run.ticket = ++m_ticket;
    run.cancelled = std::make_shared<std::atomic<bool>>(false);
    run.watcher = new QFutureWatcher<std::vector<SearchResult>>(this);
    // The task holds its own references: the database and the flag outlive a cancelled run.
    std::shared_ptr<const MotionDatabase> database = m_database;
    std::shared_ptr<std::atomic<bool>> flag = run.cancelled;
    const int ticket = run.ticket;
    connect(run.watcher, &QFutureWatcherBase::finished, this, [this, ticket] {
        auto it = std::find_if(m_runs.begin(), m_runs.end(),
                               [&](const Run &r) { return r.ticket == ticket; });
        if (it == m_runs.end())
            return;
        const bool current = ticket == m_ticket && !it->cancelled->load();
        std::vector<SearchResult> results =
            current ? it->watcher->result() : std::vector<SearchResult>();
        it->watcher->deleteLater();
        m_runs.erase(it);
        if (current)
            emit finished(ticket, results);
    });
    run.watcher->setFuture(QtConcurrent::run([database, query, options, flag] {
        if (!database)
            return std::vector<SearchResult>();
        return SearchEngine::search(*database, query, options, flag.get());
    }));
    m_runs.push_back(run);
    return run.ticket;
}

void LiveSearch::cancel()
{
    for (Run &run : m_runs)
        run.cancelled->store(true);
}

bool LiveSearch::isRunning() const
{
    return std::any_of(m_runs.begin(), m_runs.end(),
                       [](const Run &r) { return r.watcher->isRunning(); });
}

} // namespace ms
