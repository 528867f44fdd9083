#pragma once

#include "Result.h"
#include "TranslatedCommand.h"
#include "sketch/Sketch.h"
#include "sketch/SketchRecognizer.h"

#include <QGraphicsView>
#include <QPointer>
#include <QUndoStack>

#include <optional>

class QAction;
class QMenu;
class QSinglePointEvent;
class QUndoCommand;

namespace ms {

class Storyboard;
class StrokesItem;

// The drawing canvas of one storyboard keyframe: a 400 x 400 sheet (scene coordinates are the
// sketch's canvas pixels, y down) scaled to fit the widget. Mouse, pen or tablet draws
// strokes; right-click, the eraser tool or a pen's eraser end removes the stroke under the
// cursor. After every edit the strokes are recognised and the stick figure read from them is
// laid over the drawing, so the animator sees at once what the search will see; a misread
// joint can be dragged into place with the joints tool.
//
// The drawing is a keyframe of a Storyboard, which every edit changes through one command on
// the undo stack given with setUndoStack(); the canvas redraws from the storyboard's signals,
// so an edit undone from anywhere shows here when it is the keyframe shown.
// StrokesItem paints the strokes; StickFigureOverlay the figure read from them.
class SketchCanvas : public QGraphicsView
{
    Q_OBJECT
public:
    // Trail: a stroke that starts on (or passes) a hand, a foot or the pelvis of the figure
    // read says how that joint moves around this keyframe (Trail).
    enum class Tool { Draw, Erase, Joints, Trail };
    Q_ENUM(Tool)

    explicit SketchCanvas(QWidget *parent = nullptr);
    ~SketchCanvas() override;

    static QRectF canvasRect() { return {0, 0, 400, 400}; }

    // The storyboard whose keyframes the canvas shows and edits: the document's, or (nullptr)
    // one of its own with a single keyframe. Not owned.
    void setStoryboard(Storyboard *storyboard);
    Storyboard *storyboard() const;
    // Shows the storyboard's keyframe with this key (no edit, no undo step); a half-drawn
    // stroke is dropped.
    void showKeyframe(int key);
    int keyframeKey() const { return m_key; }
    // The keyframe shown (an empty one while its key names none).
    const SketchKeyframe &keyframe() const;
    // Draws previous's strokes faintly under the drawing (a copy is kept); nullptr for none.
    void setOnionSkin(const SketchKeyframe *previous);

    // Not owned; nullptr applies edits without undo.
    void setUndoStack(QUndoStack *stack) { m_undoStack = stack; }
    QUndoStack *undoStack() const { return m_undoStack; }

    Tool tool() const { return m_tool; }
    bool leftPen() const { return m_leftPen; }

    // The last recognition of the strokes (it runs after every edit).
    const Result<RecognizedFigure> &recognition() const { return m_recognition; }
    // The joints the overlay shows: the placed ones when the keyframe has them, else the
    // recognised ones; nothing when neither exists.
    std::optional<SketchJoints> shownJoints() const;
    // The line at the top of the canvas: why recognition failed, or that joints were placed.
    QString statusText() const;
    // The small note under the drawing: what the recogniser placed by proportion.
    QString guessText() const;

    // Ready-made actions for toolbars and menus; their shortcuts work while the canvas has
    // focus (B draw, E erase, J joints, T trail, L left-limb pen).
    QAction *drawAction() const { return m_drawAction; }
    QAction *eraseAction() const { return m_eraseAction; }
    QAction *jointsAction() const { return m_jointsAction; }
    QAction *trailAction() const { return m_trailAction; }
    QAction *leftPenAction() const { return m_leftPenAction; }
    QAction *clearAction() const { return m_clearAction; }
    QAction *resetJointsAction() const { return m_resetJointsAction; }
    // Checkable "any" marks for the keyframe's left arm, right arm and legs: drawn or not, the
    // search leaves them out (AnyLimbs), one undo step each.
    QMenu *anyLimbsMenu() const { return m_anyLimbsMenu; }

    QSize sizeHint() const override { return {480, 480}; }

public slots:
    void setTool(ms::SketchCanvas::Tool tool);
    void setLeftPen(bool left);
    void clear();       // all strokes and placed joints, one undo step
    void resetJoints(); // back to the recognised joints, one undo step
    // The drawing (strokes and placed joints, not the time) becomes drawing's, one undo step.
    void replaceDrawing(const ms::SketchKeyframe &drawing, ms::TranslatedCommand::Text undoText);

signals:
    // The drawing shown changed (an edit, its undo or redo).
    void keyframeChanged();
    void toolChanged(ms::SketchCanvas::Tool tool);
    void leftPenChanged(bool left);

protected:
    bool viewportEvent(QEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void drawBackground(QPainter *painter, const QRectF &rect) override;
    void drawForeground(QPainter *painter, const QRectF &rect) override;
    void changeEvent(QEvent *event) override; // LanguageChange: retranslateUi()

private:
    void retranslateUi();
    enum class Gesture { None, Draw, Erase, DragJoint };

    void push(QUndoCommand *command);
    void dropGesture();
    void refresh();
    void setAnyLimbs(); // from the "any" marks' checked states

    void press(const QSinglePointEvent &event, bool erase);
    void move(const QSinglePointEvent &event);
    void release(const QSinglePointEvent &event);
    void addPoint(const QSinglePointEvent &event);
    void eraseAt(QPointF scenePos);
    int jointAt(QPointF viewportPos) const;
    // The trail joint (kTrailJoints) a trail drawn through points leaves: the one nearest its
    // first point, else the one it passes nearest, within reach of the figure; -1 for none.
    int trailJointOf(const std::vector<Eigen::Vector2d> &points) const;
    void addTrail(const Stroke &stroke);
    QPointF toScene(QPointF viewportPos) const;

    Storyboard *m_ownStoryboard;
    QPointer<Storyboard> m_storyboard;
    int m_key = -1;
    Result<RecognizedFigure> m_recognition;
    QPointer<QUndoStack> m_undoStack;
    Tool m_tool = Tool::Draw;
    bool m_leftPen = false;

    Gesture m_gesture = Gesture::None;
    Qt::MouseButton m_gestureButton = Qt::NoButton; // the button whose release ends it
    Stroke m_live;                                  // the stroke being drawn
    bool m_liveIsTrail = false;                     // ... with the trail tool
    QString m_trailRefusal;  // why the last trail drawn was not taken, until the next gesture
    quint64 m_liveStart = 0; // event timestamp of its first point
    int m_dragJoint = -1;    // StickJoint index being dragged
    QPointF m_dragPos;       // where it is, scene coordinates

    StrokesItem *m_onionItem = nullptr;
    StrokesItem *m_strokesItem = nullptr;
    StrokesItem *m_liveItem = nullptr;
    class TrailsItem *m_trailsItem = nullptr;
    class TrailsItem *m_liveTrailItem = nullptr;

    QAction *m_drawAction = nullptr;
    QAction *m_eraseAction = nullptr;
    QAction *m_jointsAction = nullptr;
    QAction *m_trailAction = nullptr;
    QAction *m_leftPenAction = nullptr;
    QAction *m_clearAction = nullptr;
    QAction *m_resetJointsAction = nullptr;
    QMenu *m_anyLimbsMenu = nullptr;
    QAction *m_anyLeftArm = nullptr;
    QAction *m_anyRightArm = nullptr;
    QAction *m_anyLegs = nullptr;
};

} // namespace ms
