#pragma once

#include "models/MotionBelt.h"

#include <QFuture>
#include <QObject>
#include <QVariant>

#include <memory>
#include <vector>

template <typename T> class QFutureWatcher;

namespace ms {

class MotionDatabase;

// The Motion Belts of a list of a database's clips, each built once, off the UI thread, when
// it is first asked for, for item models that hand them to views in BeltRole. A view asks for
// a row's belt every time it paints the row; building it there (the key poses copied, the best
// view of each chosen) stalled scrolling and every new result list, and building every clip's
// belt ahead (a library of thousands) took the cores from the search and its dataChanged
// storms from the views. Until a belt is ready its entry holds a placeholder (the clip's
// length and matched span, no poses), so rows keep their height and the strip is drawn empty.
class MotionBeltCache : public QObject
{
    Q_OBJECT
public:
    struct Entry
    {
        int motion = -1;
        int spanStart = -1, spanEnd = -1;
    };

    explicit MotionBeltCache(QObject *parent = nullptr);
    // Cancels the build; the worker holds only the database and the entries, not the cache,
    // so it need not be waited for.
    ~MotionBeltCache() override;

    // Forgets every belt; `entries` get theirs as they are asked for. A build still running
    // for the previous entries is cancelled and its belts never arrive.
    void reset(std::shared_ptr<const MotionDatabase> database, std::vector<Entry> entries);
    void clear() { reset(nullptr, {}); }

    int size() const { return int(m_belts.size()); }
    // Entry i's belt (a MotionBelt; shared, so cheap to copy), the placeholder until ready;
    // asking for it has it built (ready follows).
    QVariant belt(int i) const;
    bool isReady(int i) const;
    // Entry i's full belt now: the cached one when ready, else built here.
    MotionBelt beltNow(int i) const;

signals:
    // Entries first..last have their belts.
    void ready(int first, int last);

private:
    void request(int i) const;
    void build();
    void take(int begin, int end);
    void stop();

    std::shared_ptr<const MotionDatabase> m_database;
    std::vector<Entry> m_entries;
    std::vector<QVariant> m_belts;
    std::vector<bool> m_ready;
    // Asking is const (item models' data()); what was asked is the cache's own bookkeeping.
    mutable std::vector<bool> m_asked;
    mutable std::vector<int> m_queue; // asked, not yet given to a build
    mutable bool m_buildPosted = false;
    std::vector<int> m_building; // the running build's entries, in its result order
    QFuture<MotionBelt> m_future;
    QFutureWatcher<MotionBelt> *m_watcher = nullptr;
};

} // namespace ms
