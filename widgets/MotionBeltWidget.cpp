#include "MotionBeltWidget.h"

#include "MotionBeltPainter.h"
#include "MotionBeltTimelinePainter.h"
#include "models/FrameNumbering.h"

#include <QContextMenuEvent>
#include <QDrag>
#include <QMenu>
#include <QPainter>
#include <QScrollBar>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace ms {

namespace {

constexpr int kDragThreshold = 3;
constexpr double kWheelZoomPerStep = 1.25;

std::atomic<int> g_anonymousClips = 0;

} // namespace

MotionBeltWidget::MotionBeltWidget(QWidget *parent)
    : QWidget(parent), m_scrollBar(new QScrollBar(Qt::Horizontal, this)),
      m_layout(m_belt, *this, *m_scrollBar)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    m_scrollBar->setSingleStep(20);
    connect(m_scrollBar, &QScrollBar::valueChanged, this, [this](int value) {
        if (value != scrollOffset()) {
            m_layout.setOffset(value);
            update();
        }
    });
    connect(&m_thumbnails, &MotionBeltThumbnails::rendered, this,
            [this](const QString &key, int keyframe) {
                if (key == cacheKey(keyframe)) {
                    update();
                    emit thumbnailReady(keyframe);
                }
            });
    updateScrollBar();
}

MotionBeltWidget::~MotionBeltWidget() = default;

void MotionBeltWidget::setBelt(const MotionBelt &belt, const QString &clipId)
{
    m_belt = belt;
    m_belt.frameCount = std::max(0, m_belt.frameCount);
    m_clipId = clipId.isEmpty() ? u"#anonymous-"_qs + QString::number(++g_anonymousClips) : clipId;
    m_playhead = std::clamp(m_playhead, 0, std::max(0, m_belt.frameCount - 1));
    m_selFirst = m_selLast = m_anchor = -1;
    m_drag = Drag::None;
    zoomToFit();
}

void MotionBeltWidget::clear()
{
    setBelt({}, u"#empty"_qs);
}

void MotionBeltWidget::setTimeUnit(TimeUnit unit)
{
    m_unit = unit;
    update();
}

// ---- zoom and scroll ----------------------------------------------------------------------

int MotionBeltWidget::scrollOffset() const
{
    return int(std::lround(m_layout.offset()));
}

void MotionBeltWidget::setScrollOffset(int pixels)
{
    m_layout.setOffset(pixels);
    updateScrollBar();
    update();
}

void MotionBeltWidget::zoomAt(double pixelsPerFrame, double x)
{
    m_layout.zoomAt(pixelsPerFrame, x);
    updateScrollBar();
    update();
}

void MotionBeltWidget::zoomIn()
{
    zoomAt(pixelsPerFrame() * kWheelZoomPerStep, xForFrame(m_playhead));
}

void MotionBeltWidget::zoomOut()
{
    zoomAt(pixelsPerFrame() / kWheelZoomPerStep, xForFrame(m_playhead));
}

void MotionBeltWidget::zoomToFit()
{
    m_layout.zoomToFit();
    updateScrollBar();
    update();
}

void MotionBeltWidget::updateScrollBar()
{
    const int range = m_layout.scrollRange();
    m_layout.setOffset(std::clamp(m_layout.offset(), 0.0, double(range)));
    const QSignalBlocker blocker(m_scrollBar);
    m_scrollBar->setRange(0, range);
    m_scrollBar->setPageStep(std::max(1, width()));
    m_scrollBar->setValue(scrollOffset());
    m_scrollBar->setEnabled(range > 0);
}

void MotionBeltWidget::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    const int bar = m_scrollBar->sizeHint().height();
    m_scrollBar->setGeometry(0, height() - bar, width(), bar);
    m_layout.followWidth();
    updateScrollBar();
}

// ---- playhead and selection ---------------------------------------------------------------

void MotionBeltWidget::setPlayhead(int frame)
{
    frame = std::clamp(frame, 0, std::max(0, m_belt.frameCount - 1));
    if (frame == m_playhead)
        return;
    const double x = xForFrame(m_playhead);
    const bool wasVisible = x >= 0 && x <= width();
    m_playhead = frame;
    // Playing pages the view along with the playhead, unless the user scrolled it away.
    if (wasVisible && m_drag == Drag::None)
        ensureVisible(frame);
    update();
}

void MotionBeltWidget::ensureVisible(int frame)
{
    if (!m_layout.scrollToShow(frame))
        return;
    updateScrollBar();
    update();
}

void MotionBeltWidget::requestFrame(int frame)
{
    frame = std::clamp(frame, 0, std::max(0, m_belt.frameCount - 1));
    if (m_belt.frameCount == 0 || frame == m_playhead)
        return;
    m_playhead = frame;
    ensureVisible(frame);
    update();
    emit frameRequested(frame);
}

void MotionBeltWidget::setSelection(int first, int last)
{
    if (m_belt.frameCount == 0 || first < 0 || last < 0) {
        clearSelection();
        return;
    }
    const int end = m_belt.frameCount - 1;
    m_selFirst = std::clamp(std::min(first, last), 0, end);
    m_selLast = std::clamp(std::max(first, last), 0, end);
    update();
}

void MotionBeltWidget::clearSelection()
{
    m_selFirst = m_selLast = m_anchor = -1;
    update();
}

void MotionBeltWidget::emitSelection()
{
    emit rangeSelected(m_selFirst, m_selLast);
}

void MotionBeltWidget::extendSelection(int frame)
{
    if (m_belt.frameCount == 0)
        return;
    if (!hasSelection() || m_anchor < 0)
        m_anchor = m_playhead;
    frame = std::clamp(frame, 0, m_belt.frameCount - 1);
    setSelection(m_anchor, frame);
    requestFrame(frame);
    emitSelection();
}

// ---- input --------------------------------------------------------------------------------

void MotionBeltWidget::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_belt.frameCount == 0) {
        QWidget::mousePressEvent(event);
        return;
    }
    const QPointF pos = event->position();
    m_pressPos = pos.toPoint();
    m_pressFrame = frameAt(pos.x());
    const bool onPlayhead = std::abs(pos.x() - xForFrame(m_playhead)) <= 4;
    if (rulerRect().contains(m_pressPos)) {
        m_drag = Drag::Playhead;
        m_grabOffset = 0;
        requestFrame(m_pressFrame);
    } else if (onPlayhead) {
        // The line is held where it was grabbed: it does not jump to the frame beside it.
        m_drag = Drag::Playhead;
        m_grabOffset = pos.x() - xForFrame(m_playhead);
    } else if (stripRect().contains(m_pressPos)) {
        m_drag = Drag::Select;
        m_anchor = m_pressFrame;
        m_oldFirst = m_selFirst;
        m_oldLast = m_selLast;
    }
}

std::optional<FrameReference> MotionBeltWidget::frameReferenceAt(const QPoint &pos) const
{
    if (!m_source.isValid() || m_belt.frameCount == 0)
        return std::nullopt;
    FrameReference frame = m_source;
    const int k = thumbnailAt(pos);
    frame.frame = k >= 0 ? m_belt.frames[size_t(k)] : frameAt(pos.x());
    return frame;
}

// The pose pressed leaves the widget: the range being dragged was not what the user meant,
// so the selection of before the press comes back.
void MotionBeltWidget::dragFrameOut()
{
    const std::optional<FrameReference> frame = frameReferenceAt(m_pressPos);
    if (!frame)
        return;
    m_drag = Drag::None;
    if (m_oldFirst >= 0)
        setSelection(m_oldFirst, m_oldLast);
    else
        clearSelection();
    auto *drag = new QDrag(this);
    drag->setMimeData(frame->toMimeData());
    const int k = thumbnailAt(m_pressPos);
    if (k >= 0) {
        const QSize size = m_layout.thumbnailSize();
        drag->setPixmap(QPixmap::fromImage(
            MotionBeltPainter::renderPose(m_belt.poses[size_t(k)], size, devicePixelRatioF())));
        drag->setHotSpot(QPoint(size.width() / 2, size.height() / 2));
    }
    drag->exec(Qt::CopyAction, Qt::CopyAction);
}

void MotionBeltWidget::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    switch (m_drag) {
    case Drag::None: {
        const bool onPlayhead =
            m_belt.frameCount > 0 &&
            (rulerRect().contains(pos.toPoint()) || std::abs(pos.x() - xForFrame(m_playhead)) <= 4);
        if (onPlayhead)
            setCursor(Qt::SizeHorCursor);
        else
            unsetCursor();
        break;
    }
    case Drag::Playhead:
        requestFrame(frameAt(pos.x() - m_grabOffset));
        break;
    case Drag::Select:
        if ((pos.y() < 0 || pos.y() > height()) && m_source.isValid()) {
            dragFrameOut();
            break;
        }
        if (std::abs(pos.x() - m_pressPos.x()) >= kDragThreshold || hasSelection()) {
            setSelection(m_anchor, frameAt(pos.x()));
            ensureVisible(frameAt(pos.x()));
        }
        break;
    }
}

void MotionBeltWidget::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        QWidget::mouseReleaseEvent(event);
        return;
    }
    const Drag drag = m_drag;
    m_drag = Drag::None;
    if (drag != Drag::Select)
        return;
    const QPointF pos = event->position();
    if (std::abs(pos.x() - m_pressPos.x()) >= kDragThreshold) {
        setSelection(m_anchor, frameAt(pos.x()));
        emitSelection();
    } else {
        // A click on the strip: the playhead goes to the key pose clicked, or to the frame
        // there, and the selection goes away.
        const bool had = hasSelection();
        clearSelection();
        if (had)
            emitSelection();
        const int k = thumbnailAt(pos.toPoint());
        requestFrame(k >= 0 ? m_belt.frames[size_t(k)] : frameAt(pos.x()));
    }
}

void MotionBeltWidget::wheelEvent(QWheelEvent *event)
{
    const QPoint angle = event->angleDelta();
    const int delta = angle.y() != 0 ? angle.y() : angle.x();
    if (event->modifiers() & Qt::ControlModifier) {
        zoomAt(pixelsPerFrame() * std::pow(kWheelZoomPerStep, delta / 120.0),
               event->position().x());
    } else if (!event->pixelDelta().isNull()) {
        const QPoint pixels = event->pixelDelta();
        setScrollOffset(scrollOffset() - (pixels.x() != 0 ? pixels.x() : pixels.y()));
    } else {
        setScrollOffset(scrollOffset() - int(std::lround(delta / 120.0 * width() / 8.0)));
    }
    event->accept();
}

void MotionBeltWidget::keyPressEvent(QKeyEvent *event)
{
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    const bool ctrl = event->modifiers() & Qt::ControlModifier;
    auto neighborKeyframe = [this](int direction) {
        const std::vector<int> &frames = m_belt.frames;
        if (direction > 0) {
            const auto next = std::upper_bound(frames.begin(), frames.end(), m_playhead);
            return next == frames.end() ? m_belt.frameCount - 1 : *next;
        }
        const auto previous = std::lower_bound(frames.begin(), frames.end(), m_playhead);
        return previous == frames.begin() ? 0 : *std::prev(previous);
    };
    int target = -1;
    switch (event->key()) {
    case Qt::Key_Left:
        target = ctrl ? neighborKeyframe(-1) : m_playhead - 1;
        break;
    case Qt::Key_Right:
        target = ctrl ? neighborKeyframe(1) : m_playhead + 1;
        break;
    case Qt::Key_Home:
        target = 0;
        break;
    case Qt::Key_End:
        target = m_belt.frameCount - 1;
        break;
    case Qt::Key_Escape:
        if (hasSelection()) {
            clearSelection();
            emitSelection();
        }
        return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomIn();
        return;
    case Qt::Key_Minus:
        zoomOut();
        return;
    case Qt::Key_0:
        zoomToFit();
        return;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    if (m_belt.frameCount == 0)
        return;
    if (shift)
        extendSelection(target);
    else
        requestFrame(target);
}

bool MotionBeltWidget::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip && m_belt.frameCount > 0) {
        const QPoint pos = static_cast<QHelpEvent *>(event)->pos();
        const int k = thumbnailAt(pos);
        const int frame = k >= 0 ? m_belt.frames[size_t(k)] : frameAt(pos.x());
        const double fps = m_belt.fps > 0 ? m_belt.fps : 30;
        const QString where =
            tr("frame %1 (%L2 s)").arg(FrameNumbering::text(frame)).arg(frame / fps, 0, 'f', 2);
        QToolTip::showText(static_cast<QHelpEvent *>(event)->globalPos(),
                           k >= 0 ? tr("Key pose %1 of %2, %3; click to go there, drag it "
                                       "out to the storyboard to search for it")
                                        .arg(k + 1)
                                        .arg(m_belt.frames.size())
                                        .arg(where)
                                  : where,
                           this);
        return true;
    }
    return QWidget::event(event);
}

void MotionBeltWidget::contextMenuEvent(QContextMenuEvent *event)
{
    QMenu menu(this);
    QAction *seconds = menu.addAction(tr("Time in &Seconds"));
    seconds->setCheckable(true);
    seconds->setChecked(m_unit == TimeUnit::Seconds);
    connect(seconds, &QAction::toggled, this,
            [this](bool on) { setTimeUnit(on ? TimeUnit::Seconds : TimeUnit::Frames); });
    menu.addSeparator();
    menu.addAction(tr("Zoom &In"), QKeySequence(Qt::Key_Plus), this, &MotionBeltWidget::zoomIn);
    menu.addAction(tr("Zoom &Out"), QKeySequence(Qt::Key_Minus), this, &MotionBeltWidget::zoomOut);
    menu.addAction(tr("&Fit Clip"), QKeySequence(Qt::Key_0), this, &MotionBeltWidget::zoomToFit);
    QAction *clearAction = menu.addAction(tr("&Clear Selection"), this, [this] {
        clearSelection();
        emitSelection();
    });
    clearAction->setEnabled(hasSelection());
    const QPoint at = event->reason() == QContextMenuEvent::Mouse
                          ? event->pos()
                          : QPoint(int(xForFrame(m_playhead)), stripRect().center().y());
    if (const std::optional<FrameReference> frame = frameReferenceAt(at)) {
        menu.addSeparator();
        menu.addAction(tr("&Use Frame %1 as Keyframe").arg(FrameNumbering::text(frame->frame)),
                       this, [this, f = *frame] { emit poseRequested(f); });
    }
    menu.exec(event->globalPos());
}

// ---- thumbnails ---------------------------------------------------------------------------

QString MotionBeltWidget::cacheKey(int keyframe) const
{
    return MotionBeltThumbnails::key(m_clipId, keyframe, m_layout.thumbnailSize(),
                                     devicePixelRatioF());
}

bool MotionBeltWidget::isThumbnailCached(int keyframe) const
{
    return m_thumbnails.contains(cacheKey(keyframe));
}

// The cached image, or null after asking the worker for it.
const QImage *MotionBeltWidget::thumbnail(int keyframe)
{
    const QString key = cacheKey(keyframe);
    const QImage *image = m_thumbnails.image(key);
    if (!image)
        m_thumbnails.request(key, keyframe, m_belt.poses[size_t(keyframe)],
                             m_layout.thumbnailSize(), devicePixelRatioF());
    return image;
}

void MotionBeltWidget::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    MotionBeltTimelinePainter(painter, palette(), m_layout)
        .paint(m_playhead, m_selFirst, m_selLast, m_unit == TimeUnit::Frames,
               [this](int keyframe) { return thumbnail(keyframe); });
}

} // namespace ms
