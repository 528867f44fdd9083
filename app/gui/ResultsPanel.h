#pragma once

#include <QWidget>

#include <memory>
#include <vector>

class QAction;
class QComboBox;

namespace ms {

class ClipListView;
class MotionDatabase;
class SearchResultsModel;
class SegmentChoiceModel;
class SegmentsModel;
struct SearchResult;

// The Matching Clips panel: which segment of the storyboard (each row names its best clip),
// that segment's results as Motion Belts, best first, and the Use button. The segments model
// holds every segment's results; the panel shows one segment's at a time.
class ResultsPanel : public QWidget
{
    Q_OBJECT
public:
    ResultsPanel(SegmentsModel *segments, QWidget *parent = nullptr);

    ClipListView *list() const { return m_list; }
    SearchResultsModel *model() const { return m_model; }
    QComboBox *segmentChoice() const { return m_segmentChoice; }
    int currentSegment() const;
    void setUseAction(QAction *use);
    void setDatabase(std::shared_ptr<const MotionDatabase> database);

    // The sketch's segments changed (their number, their keyframes).
    void updateSegments();
    // A segment's new results; with playFirst, the first becomes current (and plays) when the
    // segment is the one shown. Whether it did.
    bool setResults(int segment, const std::vector<SearchResult> &results, bool playFirst);
    // The segment a storyboard keyframe belongs to is shown, and again once the segments
    // change (a keyframe that starts a segment of its own is searched a moment later).
    void showSegmentOfKeyframe(int keyframe);
    void retranslateUi();

private:
    void showSegment(int segment);
    void fitPopup();

    SegmentsModel *m_segments;
    SegmentChoiceModel *m_segmentTitles;
    QComboBox *m_segmentChoice;
    ClipListView *m_list;
    SearchResultsModel *m_model;
    std::shared_ptr<const MotionDatabase> m_database;
    int m_keyframe = -1; // the storyboard keyframe being drawn, whose segment is shown
    int m_shown = -1;    // the segment the list shows
};

} // namespace ms
