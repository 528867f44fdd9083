#pragma once

#include <QFuture>
#include <QObject>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <memory>
#include <utility>

namespace ms {

// The newest answer wins. run() starts work on Qt's thread pool and hands its result to `done`
// on the context object's thread, unless run() or cancel() is called again first: then that
// result is dropped and the work is asked to stop through the flag it is given. This is what
// an interactive view needs when every stroke or keystroke asks again (a search, a sketch's
// reading, a clip's belt): it never waits for an answer and never shows a stale one. A
// context destroyed before the answer comes gets none (QFuture::then with a context).
template <typename T> class LatestOnly
{
public:
    explicit LatestOnly(QObject *context) : m_context(context) {}
    ~LatestOnly() { cancel(); }
    LatestOnly(const LatestOnly &) = delete;
    LatestOnly &operator=(const LatestOnly &) = delete;

    // work: T(const std::atomic<bool> &stop), which may return early once stop is set;
    // done: void(T).
    template <typename Work, typename Done> void run(Work work, Done done)
    {
        cancel();
        auto stop = std::make_shared<std::atomic<bool>>(false);
        m_stop = stop;
        m_work = QtConcurrent::run([work = std::move(work), stop] { return work(*stop); });
        // Handed on in a later turn of the context's event loop, never inside run(): work that
        // is done before then() is attached has its continuation called at once, on this
        // thread, and its result would be handed on ahead of a run() that follows this one.
        auto posted = std::make_shared<std::atomic<bool>>(false);
        m_posted = posted;
        m_delivery = m_work.then(
            m_context, [stop, posted, done = std::move(done), context = m_context](T result) {
                posted->store(true);
                QMetaObject::invokeMethod(
                    context,
                    [stop, posted, done, result]() mutable {
                        posted->store(false);
                        if (!stop->load())
                            done(std::move(result));
                    },
                    Qt::QueuedConnection);
            });
    }
    // The run going on, if any, is dropped: its result is not handed on.
    void cancel()
    {
        if (m_stop)
            m_stop->store(true);
    }
    // Whether the newest run's result is still to come (its work, or its delivery).
    bool isRunning() const { return !m_delivery.isFinished() || (m_posted && m_posted->load()); }
    // Waits for the newest run's work: for owners whose work must not outlive them. Call
    // cancel() first: Qt runs work not yet started on the waiting thread, and its result would
    // then be handed on before this returns.
    void waitForFinished() { m_work.waitForFinished(); }

private:
    QObject *m_context;
    std::shared_ptr<std::atomic<bool>> m_stop;
    std::shared_ptr<std::atomic<bool>> m_posted; // the newest result waits in the event loop
    QFuture<T> m_work;
    QFuture<void> m_delivery;
};

} // namespace ms
