#pragma once

#include "TranslatedCommand.h"
#include "models/FrameReference.h"
#include "sketch/Sketch.h"

#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QToolButton;
class QUndoCommand;
class QUndoStack;

namespace ms {

class KeyframeTimeline;
class SketchCanvas;
class Storyboard;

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

    // The storyboard shown and edited: the document's, or (nullptr) one of the panel's own.
    // Not owned.
    void setStoryboard(Storyboard *storyboard);
    Storyboard *storyboard() const { return m_board; }
    const Sketch &sketch() const;
    // Replaces the whole storyboard (opening a file); the undo history starts afresh.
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
    void insertKeyframe(const SketchKeyframe &drawing, TranslatedCommand::Text undoText);

public slots:
    void addKeyframe();
    void duplicateKeyframe();
    void removeKeyframe();
    void nextKeyframe();
    void previousKeyframe();

signals:
    // After any edit: a stroke, a joint, a keyframe added, removed or moved in time.
    void sketchChanged();
    // Another sketch was put in place of the one there (opened, not drawn).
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
    // The storyboard's layout changed: the strip again, and focus the current keyframe.
    void showLayout(int focus);
    void retime(int index, double time);
    void startSegment(bool starts);
    void push(QUndoCommand *command);

    Storyboard *m_ownBoard;
    Storyboard *m_board = nullptr;
    int m_current = -1;
    KeyframeTimeline *m_strip;
    SketchCanvas *m_canvas;
    QDoubleSpinBox *m_time;
    QCheckBox *m_newSegment;
    QToolButton *m_addButton = nullptr;
    QToolButton *m_duplicateButton = nullptr;
    QToolButton *m_removeButton = nullptr;
    QLabel *m_timeLabel = nullptr;
    QUndoStack *m_ownStack;
    QUndoStack *m_stack; // m_ownStack, or the document's
};

} // namespace ms
