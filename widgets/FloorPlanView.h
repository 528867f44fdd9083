#pragma once

#include <Eigen/Core>

#include <QPointer>
#include <QWidget>

#include <vector>

class QUndoStack;

namespace ms {

class Storyboard;

// The floor seen from above (issue 25's Floor Plan): metres, x to the right and z down the
// screen, as a Y-up scene is seen from over it. It shows the storyboard's route, where its
// keyframes are pinned along it, and the path the composed motion's pelvis walks. A drag draws
// the route anew; a click on the route pins the current keyframe there (a click on its pin
// again unpins it), a pin dragged slides along the route; the context menu clears the route or
// unpins; Esc drops a drag under way. Every edit is a command on the storyboard's undo history,
// so it is undone with the drawings'. The view frames the route and the walked path until the
// wheel zooms it (about the cursor) or the middle button pans it; Home frames them again.
class FloorPlanView : public QWidget
{
    Q_OBJECT
public:
    explicit FloorPlanView(QWidget *parent = nullptr);

    void setStoryboard(Storyboard *storyboard);
    void setUndoStack(QUndoStack *stack) { m_stack = stack; }
    // The keyframe (by index) a click pins.
    void setCurrentKeyframe(int index);
    // Where the composed motion's pelvis goes over the floor, in metres (RouteBend::pelvisPath;
    // empty: nothing shown).
    void setWalkedPath(std::vector<Eigen::Vector2d> path);
    const std::vector<Eigen::Vector2d> &walkedPath() const { return m_walked; }

    // Screen and floor, for tests that draw on the plan as a user does.
    QPointF toScreen(const Eigen::Vector2d &floor) const;
    Eigen::Vector2d toFloor(const QPointF &screen) const;

    QSize sizeHint() const override { return {320, 320}; }

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void changeEvent(QEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override; // Esc: the drag drawn so far is dropped
    void focusOutEvent(QFocusEvent *event) override;

private:
    void retranslate();
    void cancelDrawing();
    // Frames the route, the walked path and the origin, unless a drag is under way or the
    // user has zoomed or panned (force: whatever they did, Home).
    void fit(bool force = false);
    // The key of the keyframe whose pin is under the screen point, or -1.
    int pinAt(const QPointF &at) const;
    void click(const QPointF &at);
    void paintGrid(QPainter &painter) const;
    void paintPins(QPainter &painter) const;

    QPointer<Storyboard> m_storyboard;
    QUndoStack *m_stack = nullptr;
    int m_current = 0;
    std::vector<Eigen::Vector2d> m_walked;
    std::vector<Eigen::Vector2d> m_drawing; // the route being drawn
    bool m_pressed = false;
    int m_draggedPin = -1;       // the key of the keyframe whose pin is being dragged
    double m_draggedAt = 0;      // where along the route (0..1) it is now
    bool m_pinMoved = false;     // ... and whether it has left where it was
    bool m_panning = false;      // the middle button is held
    QPointF m_panFrom;           // where it was last
    bool m_viewedByUser = false; // zoomed or panned: the route's edits do not reframe
    // The view: the floor point at the widget's centre and pixels per metre.
    Eigen::Vector2d m_centre = Eigen::Vector2d::Zero();
    double m_scale = 20;
};

} // namespace ms
