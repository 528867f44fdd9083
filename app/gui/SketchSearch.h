#pragma once

#include "LatestOnly.h"
#include "search/LiveSearch.h"
#include "sketch/Sketch.h"
#include "sketch/SketchQuery.h"

#include <QObject>

#include <memory>

namespace ms {

class MotionDatabase;
class PoseLifter;

// Keeps the search up to date with the storyboard: a change has the sketch read at once
// (recognised and lifted, ~17 ms a keyframe over Bandai; keyframes drawn as they were keep
// their readings) on a worker thread, and each of its segments searched in the background with
// its own LiveSearch. Changes made while a reading runs are read together once it is in, and
// newer results supersede older searches, so the window never waits and results never lag
// behind the drawing.
class SketchSearch : public QObject
{
    Q_OBJECT
public:
    explicit SketchSearch(QObject *parent = nullptr);
    ~SketchSearch() override;

    void setDatabase(std::shared_ptr<const MotionDatabase> database);
    const MotionDatabase *database() const { return m_database.get(); }
    void setTop(int top) { m_top = top; }
    int top() const { return m_top; }

public slots:
    void sketchChanged(const ms::Sketch &sketch);
    // Searches now, without waiting.
    void searchNow();

    int segmentCount() const { return int(m_segments.size()); }
    // The keyframes of each segment, as last searched.
    const std::vector<std::vector<int>> &segments() const { return m_segments; }
    // The sketch last read and what was read of each of its keyframes (recognised figure, 3D
    // readings): what the results now coming were searched for.
    // (Both until the next reading is in.)
    const Sketch &readSketch() const { return m_read->sketch; }
    const std::vector<KeyframeReading> &readings() const { return m_read->readings; }
    // The times of each segment's keyframes as last searched (those read), in seconds: what a
    // composition's timing follows.
    const std::vector<std::vector<double>> &keyTimes() const { return m_keyTimes; }
    // Each segment's keyframes as drawn, from the same reading as keyTimes().
    const std::vector<std::vector<DrawnPose>> &drawings() const { return m_drawings; }
    // The sketch keyframes those are (the ones read), per segment.
    const std::vector<std::vector<int>> &readKeyframes() const { return m_readKeyframes; }

signals:
    // segments() changed (a keyframe was split off, or joined back).
    void segmentsChanged();
    void resultsReady(int segment, const std::vector<ms::SearchResult> &results);
    // A new reading of the sketch: readings() and what follows from it changed.
    void readingsChanged();
    // Why there are no results ("draw a figure", "keyframe 2: no second leg found").
    void message(const QString &text);

private:
    std::shared_ptr<const MotionDatabase> m_database;
    // Shared with the reading running in the background, which may outlive a database change.
    std::shared_ptr<const PoseLifter> m_lifter;
    struct Reading;
    LatestOnly<std::shared_ptr<Reading>> m_reading{this}; // of the sketch, the newest only
    void setSegments(const std::vector<std::vector<int>> &segments);
    LiveSearch *searchOf(size_t segment);

    std::vector<std::unique_ptr<LiveSearch>> m_searches; // one per segment
    std::vector<std::vector<int>> m_segments;
    bool m_changedWhileReading = false; // the sketch changed after the running reading began
    Sketch m_sketch;
    // The sketch last read and its readings, shared with the next reading, which takes those
    // of keyframes drawn the same (not copied on every change).
    std::shared_ptr<const EarlierReadings> m_read = std::make_shared<const EarlierReadings>();
    std::vector<std::vector<double>> m_keyTimes;
    std::vector<std::vector<DrawnPose>> m_drawings;
    std::vector<std::vector<int>> m_readKeyframes;
    int m_top = 20;
};

} // namespace ms
