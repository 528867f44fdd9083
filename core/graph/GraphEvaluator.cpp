#include "graph/GraphEvaluator.h"

#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace ms {

GraphEvaluator::GraphEvaluator(QObject *parent) : QObject(parent)
{
    // A watcher's finished() comes through the event loop, never inside a wait: finish() may
    // make Qt run a queued evaluation on this thread, and a continuation called from there
    // (QFuture::then) deadlocked on the future's own lock.
    connect(&m_watcher, &QFutureWatcher<void>::finished, this, [this] {
        if (m_watched == m_generation)
            deliver();
    });
}

GraphEvaluator::~GraphEvaluator()
{
    // Told to stop, a worker ends after the node it is on; it holds its own copy and loaders,
    // so it may, and the application's thread pool waits for it before the process ends.
    if (m_run)
        m_run->progress.stop = true;
}

void GraphEvaluator::stopRun()
{
    if (!m_run)
        return;
    m_run->progress.stop = true;
    m_run.reset();
}

void GraphEvaluator::setGraph(MotionGraph *graph)
{
    if (graph == m_graph)
        return;
    stopRun();
    ++m_generation;
    m_requested = false;
    m_graph = graph;
    setBusy();
}

void GraphEvaluator::request()
{
    if (!m_graph)
        return;
    m_requested = true;
    if (!m_run && !m_startPosted) {
        m_startPosted = true;
        QTimer::singleShot(0, this, [this] {
            m_startPosted = false;
            start();
        });
    }
    setBusy();
}

void GraphEvaluator::start()
{
    if (!m_requested || m_run || !m_graph)
        return;
    m_requested = false;
    // A copy shares the results it holds (immutable) and copies only the graph's structure:
    // linear in the nodes, and the worker never touches what the GUI thread edits.
    auto run = std::make_shared<Run>(*m_graph);
    // The graph keeps the results the copy computes anew until it takes the copy's: both are
    // in memory meanwhile, and the copy's budget leaves room for the old ones.
    run->copy.setReservedBytes(m_graph->resultBytes(m_graph->outdatedNodes()));
    m_run = run;
    m_watched = ++m_generation;
    m_work = QtConcurrent::run([run] { run->copy.evaluateAll(&run->progress); });
    m_watcher.setFuture(m_work);
}

void GraphEvaluator::deliver()
{
    const std::shared_ptr<Run> run = std::exchange(m_run, nullptr);
    ++m_generation;
    if (run && m_graph && !run->progress.stop)
        m_graph->adoptResults(run->copy);
    if (m_requested)
        start(); // an edit came meanwhile
    emit evaluated();
    setBusy();
}

void GraphEvaluator::cancel()
{
    const bool stopped = m_run != nullptr || m_requested;
    stopRun();
    ++m_generation;
    m_requested = false;
    setBusy();
    if (stopped)
        emit canceled();
}

void GraphEvaluator::finish()
{
    // After a Stop the graph is outdated with nothing running: it is evaluated now too.
    if (m_graph && !isBusy() && !m_graph->outdatedNodes().isEmpty())
        m_requested = true;
    while (isBusy()) {
        if (!m_run)
            start();
        if (!m_run)
            break; // no graph
        // Qt runs work not started yet on this thread rather than wait for a worker. The
        // watcher's word comes later, for an older generation: this delivers. The future
        // waited on is a copy, since delivering may start another run.
        ++m_generation;
        QFuture<void> work = m_work;
        work.waitForFinished();
        deliver();
    }
}

int GraphEvaluator::nodesDone() const
{
    return m_run ? m_run->progress.done.load() : 0;
}

int GraphEvaluator::nodesTotal() const
{
    return m_run ? m_run->progress.total.load() : 0;
}

void GraphEvaluator::setBusy()
{
    const bool busy = isBusy();
    if (busy != m_busy) {
        m_busy = busy;
        emit busyChanged(busy);
    }
}

} // namespace ms
