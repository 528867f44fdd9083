#include "graph/GraphEvaluator.h"

#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace ms {

GraphEvaluator::GraphEvaluator(QObject *parent) : QObject(parent) {}

GraphEvaluator::~GraphEvaluator()
{
    // Stopped, the worker ends after the node it is on. It is waited for: an evaluation still
    // running when the application quits would outlive what its nodes use.
    if (m_run)
        m_run->progress.stop = true;
    m_work.waitForFinished();
}

void GraphEvaluator::setGraph(MotionGraph *graph)
{
    if (graph == m_graph)
        return;
    if (m_run)
        m_run->progress.stop = true;
    m_run.reset();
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
    run->copy.setResultBudget(m_graph->resultBudget() -
                              m_graph->resultBytes(m_graph->outdatedNodes()));
    m_run = run;
    const quint64 generation = ++m_generation;
    m_work = QtConcurrent::run([run] { run->copy.evaluateAll(&run->progress); });
    m_work.then(this, [this, generation] {
        if (generation == m_generation)
            deliver();
    });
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
    if (m_run)
        m_run->progress.stop = true;
    m_run.reset();
    ++m_generation;
    m_requested = false;
    setBusy();
    if (stopped)
        emit canceled();
}

void GraphEvaluator::finish()
{
    while (isBusy()) {
        if (!m_run)
            start();
        if (!m_run)
            break; // no graph
        // Qt runs work not started yet on this thread rather than wait for a worker, and its
        // continuation then delivers before waitForFinished() returns.
        const std::shared_ptr<Run> run = m_run;
        m_work.waitForFinished();
        if (m_run == run)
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
