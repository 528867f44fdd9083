#pragma once

#include "search/SearchEngine.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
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
    void cancel();
    bool isRunning() const;
    int latestTicket() const { return m_ticket; }

signals:
    void finished(int ticket, const std::vector<ms::SearchResult> &results);

private:
    struct Run
    {
        int ticket = 0;
        std::shared_ptr<std::atomic<bool>> cancelled;
        QFutureWatcher<std::vector<SearchResult>> *watcher = nullptr;
    };

    std::shared_ptr<const MotionDatabase> m_database;
    std::vector<Run> m_runs; // the newest last; older ones are winding down
    int m_ticket = 0;
};

} // namespace ms

Q_DECLARE_METATYPE(std::vector<ms::SearchResult>)
