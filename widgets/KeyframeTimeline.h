#pragma once

#include "sketch/Sketch.h"

#include <QWidget>

#include <vector>

namespace ms {

// The storyboard's keyframes on the sketch's timeline: each one a small card with its drawing,
// at its time on a ruler in seconds, segment starts marked. Dragging a card sideways moves the
// keyframe in time (the spacing is the timing the search looks for), past a neighbour it
// changes their order; a click makes it the current keyframe.
class KeyframeTimeline : public QWidget
{
    Q_OBJECT
public:
    explicit KeyframeTimeline(QWidget *parent = nullptr);

    // segmentStarts[k]: keyframe k starts a segment.
    void setKeyframes(const std::vector<SketchKeyframe> &keyframes,
                      const std::vector<char> &segmentStarts, int current);
    int current() const { return m_current; }

    // Where keyframe time t is drawn, and the time under x (the ruler's scale).
    double xForTime(double t) const;
    double timeForX(double x) const;
    // The card of keyframe k (widget coordinates).
    QRectF cardRect(int k) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void currentChanged(int index);
    // While a card is dragged, and when it is let go.
    void timeDragged(int index, double time);
    void timeChosen(int index, double time);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void fitScale();
    double draggedTime(double x, Qt::KeyboardModifiers modifiers) const;
    int cardAt(const QPointF &p) const;
    // The time a card stands for now (the dragged one's is where it is being dragged to).
    double timeOf(int k) const;
    std::vector<double> cardCenters() const;

    std::vector<SketchKeyframe> m_keyframes;
    std::vector<char> m_segmentStarts;
    int m_current = 0;
    double m_pixelsPerSecond = 100, m_origin = 0; // x of time 0
    int m_dragged = -1;
    bool m_moving = false;
    double m_pressX = 0, m_pressTime = 0, m_dragTime = 0;
};

} // namespace ms
