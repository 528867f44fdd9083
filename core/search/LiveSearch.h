#pragma once

#include "LatestOnly.h"
#include "search/SearchEngine.h"

#include <QObject>

#include <memory>
#include <vector>

namespace ms {

class MotionDatabase;

// Search for an interactive front end: each submitted query runs in the background and
// cancels the one before it, and only the newest query's results are delivered, so the
// window never waits and never shows stale results.
class LiveSearch : public QObject
{
    Q_OBJECT
public:
    explicit LiveSearch(QObject *parent = nullptr);
    ~LiveSearch() override;

    void setDatabase(std::shared_ptr<const MotionDatabase> database);
    const MotionDatabase *database() const { return m_database.get(); }

    // Returns the query's ticket; finished() carries the same ticket.
    int submit(const Query &query, const SearchOptions &options = {});
    void cancel() { m_latest.cancel(); }
    bool isRunning() const { return m_latest.isRunning(); }
    int latestTicket() const { return m_ticket; }

signals:
    void finished(int ticket, const std::vector<ms::SearchResult> &results);

private:
    std::shared_ptr<const MotionDatabase> m_database;
    LatestOnly<std::vector<SearchResult>> m_latest{this};
    int m_ticket = 0;
};

} // namespace ms

Q_DECLARE_METATYPE(std::vector<ms::SearchResult>)
