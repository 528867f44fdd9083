#include "search/LiveSearch.h"

#include "database/MotionDatabase.h"

namespace ms {

LiveSearch::LiveSearch(QObject *parent) : QObject(parent)
{
    qRegisterMetaType<std::vector<SearchResult>>();
}

LiveSearch::~LiveSearch()
{
    cancel();
    m_latest.waitForFinished();
}

void LiveSearch::setDatabase(std::shared_ptr<const MotionDatabase> database)
{
    cancel();
    m_database = std::move(database);
}

int LiveSearch::submit(const Query &query, const SearchOptions &options)
{
    const int ticket = ++m_ticket;
    // The task holds its own reference: the database outlives a cancelled run.
    m_latest.run(
        [database = m_database, query, options](const std::atomic<bool> &stop) {
            if (!database)
                return std::vector<SearchResult>();
            return SearchEngine::search(*database, query, options, &stop);
        },
        [this, ticket](std::vector<SearchResult> results) { emit finished(ticket, results); });
    return ticket;
}

} // namespace ms
