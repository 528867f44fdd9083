#pragma once

#include "search/LiveSearch.h"
#include "sketch/Sketch.h"

#include <QObject>
#include <QTimer>

#include <memory>

namespace ms {

class MotionDatabase;
class PoseLifter;

// Keeps the search up to date with the storyboard: a change waits a moment (more strokes
// usually follow), then the sketch is read and its first segment searched in the background;
// a newer change cancels the older search, so results never lag behind the drawing.
class SketchSearch : public QObject
{
    Q_OBJECT
public:
    explicit SketchSearch(QObject *parent = nullptr);
    ~SketchSearch() override;

    void setDatabase(std::shared_ptr<const MotionDatabase> database);
    const MotionDatabase *database() const { return m_database.get(); }
    void setTop(int top) { m_top = top; }

public slots:
    void sketchChanged(const ms::Sketch &sketch);
    // Searches now, without waiting.
    void searchNow();

signals:
    void resultsReady(const std::vector<ms::SearchResult> &results);
    // Why there are no results ("draw a figure", "keyframe 2: no second leg found").
    void message(const QString &text);

private:
    std::shared_ptr<const MotionDatabase> m_database;
    std::unique_ptr<PoseLifter> m_lifter;
    LiveSearch m_search;
    QTimer m_debounce;
    Sketch m_sketch;
    int m_top = 20;
};

} // namespace ms
