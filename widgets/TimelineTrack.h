#pragma once

#include "graph/OutputSegments.h"

#include <QStringList>
#include <QWidget>

#include <vector>

namespace ms {

class MotionBeltWidget;

// The lanes above the output's Motion Belt: each clip of the output as a bar, alternately on
// the upper and lower lane so that the bars of a blend overlap, with each blend as a pill in
// the lane between them. Bars and pills line up with the belt's frames at any zoom or scroll
// (the belt's own x for a frame). Dragging a bar's end trims the clip (its in or out, or the
// Cut that cuts it) and dragging a pill's end changes the blend's length: the drag shows the
// new value and, on release, asks for it through trimRequested.
class TimelineTrack : public QWidget
{
    Q_OBJECT
public:
    enum class HandleKind { ClipIn, ClipOut, BlendStart, BlendEnd };
    struct Handle
    {
        HandleKind kind = HandleKind::ClipIn;
        int index = 0; // the segment's or the blend's
        TrimTarget target;
    };

    TimelineTrack(MotionBeltWidget *belt, QWidget *parent = nullptr);
    // labels: one per segment (the clip's name).
    void setSegments(const OutputSegments &segments, const QStringList &labels);
    const OutputSegments &segments() const { return m_segments; }
    const std::vector<Handle> &handles() const { return m_handles; }
    // In this widget's coordinates.
    QRectF segmentRect(int segment) const;
    QRectF blendRect(int blend) const;
    QRectF handleRect(int handle) const;
    int handleAt(const QPointF &pos) const;
    // The left edge of an output frame's cell (frames are drawn as cells of one frame's width).
    double edgeX(double frame) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override { return sizeHint(); }

signals:
    void trimRequested(const ms::TrimTarget &target, int value);
    void frameRequested(int frame);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    bool event(QEvent *event) override;

private:
    int laneHeight() const;
    QRectF laneRect(int lane) const; // 0 upper, 1 blends, 2 lower
    TrimTarget draggedTarget(int handle) const;
    int draggedValue(double x) const;
    double handleFrame(int handle) const;
    double toBelt(double x) const;

    MotionBeltWidget *m_belt;
    OutputSegments m_segments;
    QStringList m_labels;
    std::vector<Handle> m_handles;
    int m_active = -1; // the handle dragged
    double m_pressX = 0, m_dragX = 0;
};

} // namespace ms
