#pragma once

#include "MotionBeltLayout.h"
#include "MotionBeltPainter.h"
#include "MotionBeltThumbnails.h"
#include "models/FrameReference.h"

#include <QWidget>

class QScrollBar;

namespace ms {

// One clip as a timeline: a ruler in seconds or frames, the key poses as thumbnails at their
// frames (each from its own best view, as Motion Belts draw them), the matched span of the
// search, a range selection and a playhead.
//
// Mouse: click or drag on the ruler or the playhead scrubs (frameRequested); drag on the strip
// selects a range (rangeSelected), a click there moves the playhead (to a key pose's frame when
// on its thumbnail); wheel scrolls, Ctrl+wheel zooms around the cursor. Keys: Left/Right step
// the playhead, Ctrl+Left/Right jump to the previous/next key pose, Home/End, Shift+arrows
// extend the selection, Escape clears it, +/- zoom, 0 fits the clip. A drag that starts on
// the strip and leaves the widget above or below carries the pose pressed (a key pose's
// thumbnail or the frame there) out as a FrameReference, to drop on the storyboard; the
// context menu offers the same as "Use Frame … as Keyframe".
//
// Thumbnails are rendered on a worker thread into images at the screen's device pixel ratio
// and cached by clip, key pose, size and ratio (MotionBeltThumbnails); until one is ready a
// placeholder is drawn. Where things sit is MotionBeltLayout's, how they look
// MotionBeltTimelinePainter's.
class MotionBeltWidget : public QWidget
{
    Q_OBJECT
public:
    enum class TimeUnit { Seconds, Frames };

    explicit MotionBeltWidget(QWidget *parent = nullptr);
    ~MotionBeltWidget() override;

    // Shows a clip. clipId names it in the thumbnail cache (a path, say); an empty id gives the
    // belt a fresh one. The zoom fits the clip, the selection is cleared, the playhead kept.
    void setBelt(const MotionBelt &belt, const QString &clipId = {});
    void clear();
    const MotionBelt &belt() const { return m_belt; }
    const QString &clipId() const { return m_clipId; }
    const FrameReference &frameSource() const { return m_source; }
    // Where the shown clip comes from (its frame is not used), so that its frames can be
    // dragged out; an invalid reference (the default) offers none.
    void setFrameSource(const FrameReference &clip) { m_source = clip; }
    // The frame a drag or the context menu at pos would offer, if any.
    std::optional<FrameReference> frameReferenceAt(const QPoint &pos) const;
    int frameCount() const { return m_belt.frameCount; }

    int playhead() const { return m_playhead; }
    // The selected range (first <= last), or -1, -1.
    int selectionFirst() const { return m_selFirst; }
    int selectionLast() const { return m_selLast; }
    bool hasSelection() const { return m_selFirst >= 0; }

    TimeUnit timeUnit() const { return m_unit; }
    void setTimeUnit(TimeUnit unit);

    // The timeline's geometry, in widget coordinates.
    double pixelsPerFrame() const { return m_layout.pixelsPerFrame(); }
    double minimumPixelsPerFrame() const { return m_layout.minimumPixelsPerFrame(); }
    double maximumPixelsPerFrame() const { return m_layout.maximumPixelsPerFrame(); }
    int scrollOffset() const;
    void setScrollOffset(int pixels);
    double xForFrame(double frame) const { return m_layout.xForFrame(frame); }
    double frameAtX(double x) const { return m_layout.frameAtX(x); } // continuous
    int frameAt(double x) const { return m_layout.frameAt(x); }      // nearest frame of the clip
    // Zoom to pixelsPerFrame (clamped) keeping the frame under x where it is.
    void zoomAt(double pixelsPerFrame, double x);
    QRect rulerRect() const { return m_layout.rulerRect(); }
    QRect stripRect() const { return m_layout.stripRect(); }
    // Where key pose k's thumbnail is drawn, or an empty rect where it is hidden (too close to
    // a neighbour at this zoom, or scrolled away).
    QRect thumbnailRect(int keyframe) const { return m_layout.thumbnailRect(keyframe); }
    // The key pose drawn there, or -1.
    int thumbnailAt(const QPoint &pos) const { return m_layout.thumbnailAt(pos); }

    // For tests and the status of the cache: thumbnails started on the worker so far, those
    // still rendering, and whether key pose k of the current clip is cached.
    int thumbnailsRequested() const { return m_thumbnails.requested(); }
    int thumbnailsPending() const { return m_thumbnails.pending(); }
    bool isThumbnailCached(int keyframe) const;

    QSize sizeHint() const override { return {800, 150}; }
    QSize minimumSizeHint() const override { return {200, 120}; }

public slots:
    void setPlayhead(int frame);
    void setSelection(int first, int last);
    void clearSelection();
    void zoomIn();
    void zoomOut();
    void zoomToFit();

signals:
    // The user moved the playhead (click, drag, keys); setPlayhead does not emit.
    void frameRequested(int frame);
    // The user chose a range (drag, Shift+arrows), first <= last; -1, -1 when cleared.
    void rangeSelected(int first, int last);
    // A thumbnail of the current clip arrived from the worker.
    void thumbnailReady(int keyframe);
    // The user asked for a frame's pose as a storyboard keyframe (context menu).
    void poseRequested(const ms::FrameReference &frame);

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;
    bool event(QEvent *event) override;

private:
    enum class Drag { None, Playhead, Select };

    QString cacheKey(int keyframe) const;
    const QImage *thumbnail(int keyframe);
    void updateScrollBar();
    void ensureVisible(int frame);
    void extendSelection(int frame);
    void requestFrame(int frame);
    void emitSelection();
    void dragFrameOut();

    MotionBelt m_belt;
    QString m_clipId;
    int m_playhead = 0;
    int m_selFirst = -1, m_selLast = -1;
    int m_anchor = -1; // the fixed end of a selection being dragged or extended
    TimeUnit m_unit = TimeUnit::Seconds;
    Drag m_drag = Drag::None;
    QPoint m_pressPos;
    int m_pressFrame = 0;
    double m_grabOffset = 0; // where on the playhead line the user holds it
    QScrollBar *m_scrollBar;
    MotionBeltLayout m_layout; // its scroll in pixels, which the scroll bar shows rounded
    FrameReference m_source;
    int m_oldFirst = -1, m_oldLast = -1;
    MotionBeltThumbnails m_thumbnails;
};

} // namespace ms
