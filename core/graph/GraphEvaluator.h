#pragma once

#include "graph/MotionGraph.h"

#include <QFuture>
#include <QFutureWatcher>
#include <QObject>

#include <memory>

namespace ms {

// Keeps a graph's results current off the GUI thread. request() after an edit (from whoever
// made it: requests in one turn of the event loop make one evaluation) evaluates a copy of the
// graph on Qt's thread pool, and the graph takes the copy's results back on this object's
// thread (MotionGraph::adoptResults); views read them with lastEvaluation() when evaluated()
// says so. An edit made while an evaluation runs lets that one finish, keeps what is still
// right of it and evaluates again, so a stream of edits still shows progress. Clip loaders
// the graph holds must be safe to call from another thread (ClipCache's are).
class GraphEvaluator : public QObject
{
    Q_OBJECT
public:
    explicit GraphEvaluator(QObject *parent = nullptr);
    ~GraphEvaluator() override;

    // Not owned; null: none. Drops the evaluation going on, which was of the old graph.
    void setGraph(MotionGraph *graph);
    MotionGraph *graph() const { return m_graph; }

    // The graph changed: evaluate what is outdated, soon. Never answers inside the call.
    void request();
    // Stops the evaluation going on and any asked for; what it computed is dropped, and the
    // graph's outdated nodes stay so until the next request().
    void cancel();
    // Waits for the evaluation going on, and one asked for (or, after cancel(), evaluates what
    // is outdated), here and now: what an export or a test needs before it reads the results.
    void finish();

    // An evaluation runs or is asked for.
    bool isBusy() const { return m_run != nullptr || m_requested; }
    // Of the evaluation going on: nodes looked at, and nodes to look at (0 before it starts).
    int nodesDone() const;
    int nodesTotal() const;

signals:
    // The graph took results: read them. More may follow (isBusy()).
    void evaluated();
    // isBusy() changed.
    void busyChanged(bool busy);
    // cancel() stopped an evaluation.
    void canceled();

private:
    struct Run
    {
        explicit Run(const MotionGraph &graph) : copy(graph) {}
        MotionGraph copy;
        EvaluationProgress progress;
    };
    void start();
    void deliver();
    void setBusy();
    void stopRun();

    MotionGraph *m_graph = nullptr;
    std::shared_ptr<Run> m_run;
    QFuture<void> m_work;
    QFutureWatcher<void> m_watcher;
    quint64 m_watched = 0;    // the generation m_watcher's run belongs to
    quint64 m_generation = 0; // of m_run: a delivery for an older one is dropped
    bool m_requested = false;
    bool m_startPosted = false;
    bool m_busy = false; // as last said by busyChanged
};

} // namespace ms
