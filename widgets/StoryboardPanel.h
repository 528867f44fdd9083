#pragma once

#include "models/FrameReference.h"
#include "sketch/Sketch.h"

#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QToolButton;
class QUndoStack;

namespace ms {

class KeyframeTimeline;
class SketchCanvas;

// The storyboard: a strip of keyframes along the sketch's timeline and the canvas of the one
// being drawn. One undo history holds every edit in the order it was made: strokes, joints,
// keyframes added, duplicated, removed and moved in time, segment starts. Undoing an edit of
// another keyframe brings that keyframe onto the canvas first, so undo never edits the wrong
// drawing; a removed keyframe comes back with its drawing and the history of its strokes (each
// keyframe has a key that stays with it whatever its place). A frame of a
// clip dropped on the panel (FrameReference's mime type) is announced with frameDropped; the
// owner turns it into a drawing and gives it to insertKeyframe (query by example).
class StoryboardPanel : public QWidget
{
    Q_OBJECT
public:
    explicit StoryboardPanel(QWidget *parent = nullptr);
    ~StoryboardPanel() override;

    const Sketch &sketch() const { return m_sketch; }
    // Replaces the whole storyboard (opening a file); the undo histories start afresh.
    void setSketch(const Sketch &sketch);
    int currentKeyframe() const { return m_current; }
    KeyframeTimeline *timeline() const { return m_strip; }
    void setCurrentKeyframe(int index);
    // The history the storyboard's edits are pushed on: its own, or the document's when a
    // window gives it one (where they mix with the node graph's in the order they were made).
    // setSketch() starts it afresh.
    QUndoStack *undoStack() const { return m_stack; }
    void setUndoStack(QUndoStack *stack);
    SketchCanvas *canvas() const { return m_canvas; }
    // A drawing for the storyboard: it fills the current keyframe when that is empty, else it
    // becomes a new keyframe after the last. One undo step on that keyframe.
    void insertKeyframe(const SketchKeyframe &drawing, const QString &undoText);

public slots:
    void addKeyframe();
    void duplicateKeyframe();
    void removeKeyframe();
    void nextKeyframe();
    void previousKeyframe();

signals:
    // After any edit: a stroke, a joint, a keyframe added, removed or moved in time.
    void sketchChanged();
    // setSketch() put another sketch in place of the one there (opened, not drawn).
    void sketchReplaced();
    // The user (or setCurrentKeyframe()) made another keyframe the current one.
    void currentKeyframeChanged(int index);
    // A clip's frame was dropped on the storyboard.
    void frameDropped(const ms::FrameReference &frame);

protected:
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dragMoveEvent(QDragMoveEvent *event) override;
    void dropEvent(QDropEvent *event) override;
    void changeEvent(QEvent *event) override; // LanguageChange: retranslateUi()

private:
    void retranslateUi();
    void rebuildStrip();
    // segments from the keyframes that start one (none: the whole sketch is one segment).
    void updateSegments();
    bool startsSegment(int index) const;
    void storeCanvas();
    // Keyframe index's new time, as an undoable step; the keyframes are put back in the order
    // of their times, each with its drawing, key and segment start.
    void retime(int index, double time);
    void applyRetime(int index, double time);
    int indexOfKey(int key) const;
    // What the keyframe commands do: a keyframe put at index (and made current), or taken out.
    void insertAt(int index, const SketchKeyframe &keyframe, int key, bool startsSegment);
    void removeAt(int index);
    // The current keyframe starts a segment (or joins the one before), as an undoable step.
    void startSegment(bool starts);
    void applySegmentStart(int key, bool starts);
    friend class RetimeCommand;
    friend class KeyframeCommand;
    friend class SegmentStartCommand;

    Sketch m_sketch;
    int m_current = 0;
    KeyframeTimeline *m_strip;
    SketchCanvas *m_canvas;
    QDoubleSpinBox *m_time;
    QCheckBox *m_newSegment;
    QToolButton *m_addButton = nullptr;
    QToolButton *m_duplicateButton = nullptr;
    QToolButton *m_removeButton = nullptr;
    QLabel *m_timeLabel = nullptr;
    std::vector<char> m_segmentStarts; // per keyframe: a segment starts here
    // The segments are the file's own layout (not consecutive runs), kept through retiming.
    bool m_ownSegmentLayout = false;
    QUndoStack *m_ownStack;
    QUndoStack *m_stack;     // m_ownStack, or the document's
    std::vector<int> m_keys; // per keyframe: its key, which its undo steps name it by
    int m_nextKey = 0;
};

} // namespace ms
