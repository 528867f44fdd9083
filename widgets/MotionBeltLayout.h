#pragma once

#include "models/MotionBelt.h"

#include <QPoint>
#include <QRect>
#include <QSize>

#include <vector>

class QScrollBar;
class QWidget;

namespace ms {

// Where a belt widget puts a clip's frames and key poses: the ruler above, the strip of
// thumbnails under it, the zoom (pixels a frame) and the scroll, and which key poses'
// thumbnails fit side by side at this zoom. It reads the widget's size, less the scroll bar
// under the strip, each time it is asked, so a widget resized before it is first shown lays
// out at once.
class MotionBeltLayout
{
public:
    static constexpr int kLaneHeight = 12; // under the thumbnails: key pose marks, matched span

    MotionBeltLayout(const MotionBelt &belt, const QWidget &view, const QScrollBar &scrollBar);

    const MotionBelt &belt() const { return m_belt; }

    QRect rulerRect() const;
    QRect stripRect() const;
    QSize thumbnailSize() const;
    // Room left and right of the clip's first and last frames: half a thumbnail and a padding.
    double margin() const;

    double pixelsPerFrame() const { return m_pixelsPerFrame; }
    double minimumPixelsPerFrame() const;
    double maximumPixelsPerFrame() const { return 48; }
    // Zoom to pixelsPerFrame (clamped) keeping the frame under x where it is.
    void zoomAt(double pixelsPerFrame, double x);
    // The whole clip in the width, scrolled to its start; the zoom then follows the width.
    void zoomToFit();
    // After the widget was resized: a fitted zoom fits the new width, another is kept where
    // the clip still fills the width.
    void followWidth();

    // Pixels scrolled, not clamped: the widget clamps it to scrollRange() as it updates its
    // scroll bar.
    double offset() const { return m_offset; }
    void setOffset(double pixels) { m_offset = pixels; }
    int scrollRange() const;
    // Scrolls so that frame is not at the edge; false where it was in view already.
    bool scrollToShow(int frame);

    double xForFrame(double frame) const;
    double frameAtX(double x) const; // continuous
    int frameAt(double x) const;     // nearest frame of the clip

    // Where key pose k's thumbnail is drawn, or an empty rect where it is hidden (too close to
    // a neighbour at this zoom, or scrolled away).
    QRect thumbnailRect(int keyframe) const;
    int thumbnailAt(const QPoint &pos) const; // the key pose drawn there, or -1
    // The key poses whose thumbnails fit at this zoom, in order.
    const std::vector<int> &shownKeyPoses() const { return m_shown; }

private:
    void layoutThumbnails();

    const MotionBelt &m_belt;
    const QWidget &m_view;
    const QScrollBar &m_scrollBar;
    std::vector<int> m_shown;
    double m_pixelsPerFrame = 1;
    double m_offset = 0;
    bool m_fit = true; // the zoom follows the width
};

} // namespace ms
