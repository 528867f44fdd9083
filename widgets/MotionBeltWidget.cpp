#include "MotionBeltWidget.h"

#include "models/FrameNumbering.h"

#include <QContextMenuEvent>
#include <QDrag>
#include <QFutureWatcher>
#include <QMenu>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QThreadPool>
#include <QToolTip>
#include <QWheelEvent>
#include <QtConcurrent>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>

namespace ms {

namespace {

constexpr int kRulerHeight = 24;
constexpr int kLaneHeight = 12; // under the thumbnails: key pose marks and the matched span
constexpr int kStripPadding = 6;
constexpr int kThumbnailGap = 4;
constexpr int kDragThreshold = 3;
constexpr double kWheelZoomPerStep = 1.25;

const QColor kPlayhead(226, 60, 48);
const QColor kSelection(52, 120, 246);
const QColor kSpan(240, 170, 30);
const QColor kCard(250, 250, 247);

std::atomic<int> g_anonymousClips = 0;

} // namespace

MotionBeltWidget::MotionBeltWidget(QWidget *parent)
    : QWidget(parent), m_scrollBar(new QScrollBar(Qt::Horizontal, this)),
      m_pool(new QThreadPool(this)), m_cache(64 * 1024) // KiB of thumbnails
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    m_pool->setMaxThreadCount(1); // a stick figure renders in well under a millisecond
    m_scrollBar->setSingleStep(20);
    connect(m_scrollBar, &QScrollBar::valueChanged, this, [this](int value) {
        if (value != int(std::lround(m_offset))) {
            m_offset = value;
            update();
        }
    });
    updateScrollBar();
}

MotionBeltWidget::~MotionBeltWidget()
{
    m_pool->clear();
    m_pool->waitForDone();
}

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

// ---- geometry -----------------------------------------------------------------------------

QRect MotionBeltWidget::rulerRect() const
{
    return {0, 0, width(), kRulerHeight};
}

QRect MotionBeltWidget::stripRect() const
{
    const int bottom = height() - m_scrollBar->sizeHint().height();
    return {0, kRulerHeight, width(), std::max(0, bottom - kRulerHeight)};
}

QSize MotionBeltWidget::thumbnailSize() const
{
    const int h = std::max(16, stripRect().height() - 2 * kStripPadding - kLaneHeight);
    return {int(std::lround(h * 0.72)), h};
}

double MotionBeltWidget::margin() const
{
    return thumbnailSize().width() / 2.0 + kStripPadding;
}

double MotionBeltWidget::minimumPixelsPerFrame() const
{
    const double span = std::max(1, m_belt.frameCount - 1);
    return std::min(maximumPixelsPerFrame(), std::max(1e-3, (width() - 2 * margin()) / span));
}

int MotionBeltWidget::scrollOffset() const
{
    return int(std::lround(m_offset));
}

void MotionBeltWidget::setScrollOffset(int pixels)
{
    m_offset = pixels;
    updateScrollBar();
    update();
}

double MotionBeltWidget::xForFrame(double frame) const
{
    return margin() + frame * m_pixelsPerFrame - m_offset;
}

double MotionBeltWidget::frameAtX(double x) const
{
    return (x + m_offset - margin()) / m_pixelsPerFrame;
}

int MotionBeltWidget::frameAt(double x) const
{
    return std::clamp(int(std::lround(frameAtX(x))), 0, std::max(0, m_belt.frameCount - 1));
}

void MotionBeltWidget::zoomAt(double pixelsPerFrame, double x)
{
    const double frame = frameAtX(x);
    m_pixelsPerFrame = std::clamp(pixelsPerFrame, minimumPixelsPerFrame(), maximumPixelsPerFrame());
    m_fit = m_pixelsPerFrame <= minimumPixelsPerFrame() * 1.0001;
    m_offset = margin() + frame * m_pixelsPerFrame - x;
    updateScrollBar();
    layoutThumbnails();
    update();
}

void MotionBeltWidget::zoomIn()
{
    zoomAt(m_pixelsPerFrame * kWheelZoomPerStep, xForFrame(m_playhead));
}

void MotionBeltWidget::zoomOut()
{
    zoomAt(m_pixelsPerFrame / kWheelZoomPerStep, xForFrame(m_playhead));
}

void MotionBeltWidget::zoomToFit()
{
    m_pixelsPerFrame = minimumPixelsPerFrame();
    m_fit = true;
    m_offset = 0;
    updateScrollBar();
    layoutThumbnails();
    update();
}

void MotionBeltWidget::updateScrollBar()
{
    const double content = 2 * margin() + std::max(0, m_belt.frameCount - 1) * m_pixelsPerFrame;
    const int range = std::max(0, int(std::ceil(content - width())));
    m_offset = std::clamp(m_offset, 0.0, double(range));
    const QSignalBlocker blocker(m_scrollBar);
    m_scrollBar->setRange(0, range);
    m_scrollBar->setPageStep(std::max(1, width()));
    m_scrollBar->setValue(scrollOffset());
    m_scrollBar->setEnabled(range > 0);
}

// The thumbnails that fit side by side at this zoom: the key poses of the matched span first,
// then the others from the first on, each kept when it overlaps none kept before. They do not
// depend on the scroll, so nothing pops in or out while scrolling.
void MotionBeltWidget::layoutThumbnails()
{
    m_shown.clear();
    const int count = int(std::min(m_belt.frames.size(), m_belt.poses.size()));
    const double needed = thumbnailSize().width() + kThumbnailGap;
    auto inSpan = [this](int k) {
        const int frame = m_belt.frames[size_t(k)];
        return frame >= m_belt.spanStart && frame <= m_belt.spanEnd;
    };
    std::vector<int> order(static_cast<size_t>(count));
    std::iota(order.begin(), order.end(), 0);
    std::stable_partition(order.begin(), order.end(), inSpan);
    for (const int k : order) {
        const double x = m_belt.frames[size_t(k)] * m_pixelsPerFrame;
        const auto next = std::lower_bound(m_shown.begin(), m_shown.end(), k);
        auto xOf = [&](int j) { return m_belt.frames[size_t(j)] * m_pixelsPerFrame; };
        if ((next != m_shown.end() && xOf(*next) - x < needed) ||
            (next != m_shown.begin() && x - xOf(*std::prev(next)) < needed))
            continue;
        m_shown.insert(next, k);
    }
}

QRect MotionBeltWidget::thumbnailRect(int keyframe) const
{
    if (!std::binary_search(m_shown.begin(), m_shown.end(), keyframe))
        return {};
    const QSize size = thumbnailSize();
    const QRect strip = stripRect();
    const int left =
        int(std::lround(xForFrame(m_belt.frames[size_t(keyframe)]) - size.width() / 2.0));
    const QRect rect(QPoint(left, strip.top() + kStripPadding), size);
    return rect.intersects(strip) ? rect : QRect();
}

int MotionBeltWidget::thumbnailAt(const QPoint &pos) const
{
    for (const int k : m_shown)
        if (thumbnailRect(k).contains(pos))
            return k;
    return -1;
}

void MotionBeltWidget::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    const int bar = m_scrollBar->sizeHint().height();
    m_scrollBar->setGeometry(0, height() - bar, width(), bar);
    if (m_fit)
        m_pixelsPerFrame = minimumPixelsPerFrame();
    else
        m_pixelsPerFrame = std::max(m_pixelsPerFrame, minimumPixelsPerFrame());
    updateScrollBar();
    layoutThumbnails();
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
    const double x = xForFrame(frame);
    const double edge = std::min(40.0, width() / 4.0);
    if (x < edge)
        m_offset -= edge - x + width() * 0.1;
    else if (x > width() - edge)
        m_offset += x - (width() - edge) + width() * 0.1;
    else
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
        const QSize size = thumbnailSize();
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
        zoomAt(m_pixelsPerFrame * std::pow(kWheelZoomPerStep, delta / 120.0),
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
    auto neighbourKeyframe = [this](int direction) {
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
        target = ctrl ? neighbourKeyframe(-1) : m_playhead - 1;
        break;
    case Qt::Key_Right:
        target = ctrl ? neighbourKeyframe(1) : m_playhead + 1;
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
    const QSize size = thumbnailSize();
    return u"%1|%2|%3x%4@%5"_qs.arg(m_clipId)
        .arg(keyframe)
        .arg(size.width())
        .arg(size.height())
        .arg(devicePixelRatioF());
}

bool MotionBeltWidget::isThumbnailCached(int keyframe) const
{
    return m_cache.contains(cacheKey(keyframe));
}

void MotionBeltWidget::requestThumbnail(int keyframe, const QString &key)
{
    if (m_pending.contains(key))
        return;
    m_pending.insert(key);
    ++m_requested;
    auto *watcher = new QFutureWatcher<QImage>(this);
    connect(watcher, &QFutureWatcher<QImage>::finished, this, [this, watcher, key, keyframe] {
        watcher->deleteLater();
        m_pending.remove(key);
        const QImage image = watcher->result();
        m_cache.insert(key, new QImage(image), std::max<qsizetype>(1, image.sizeInBytes() / 1024));
        if (key == cacheKey(keyframe)) {
            update();
            emit thumbnailReady(keyframe);
        }
    });
    watcher->setFuture(QtConcurrent::run(m_pool, &MotionBeltPainter::renderPose,
                                         m_belt.poses[size_t(keyframe)], thumbnailSize(),
                                         devicePixelRatioF()));
}

// ---- painting -----------------------------------------------------------------------------

int MotionBeltWidget::tickStep(double minPixels) const
{
    std::vector<int> steps;
    if (m_unit == TimeUnit::Seconds) {
        const double fps = m_belt.fps > 0 ? m_belt.fps : 30;
        steps = {1, 2, 5};
        for (const double seconds : {0.5, 1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 300.0})
            steps.push_back(std::max(1, int(std::lround(fps * seconds))));
    } else {
        steps = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000};
    }
    std::sort(steps.begin(), steps.end());
    for (const int step : steps)
        if (step * m_pixelsPerFrame >= minPixels)
            return step;
    return steps.back();
}

QString MotionBeltWidget::timeLabel(int frame) const
{
    if (m_unit == TimeUnit::Frames)
        return QString::number(frame);
    const int fps = std::max(1, int(std::lround(m_belt.fps > 0 ? m_belt.fps : 30)));
    const int seconds = frame / fps, rest = frame % fps;
    if (rest == 0)
        return tr("%1s").arg(seconds);
    return tr("%1s %2f").arg(seconds).arg(rest);
}

void MotionBeltWidget::drawRuler(QPainter &painter, const QRect &ruler) const
{
    const QPalette &pal = palette();
    painter.fillRect(ruler, pal.color(QPalette::Window).darker(104));
    QColor tick = pal.color(QPalette::WindowText);
    tick.setAlphaF(0.55);
    QColor minorTick = tick;
    minorTick.setAlphaF(0.25);
    if (m_belt.frameCount == 0)
        return;
    // The matched span and the selection show in the ruler too, as zones.
    const int last = m_belt.frameCount - 1;
    if (m_belt.spanStart >= 0 && m_belt.spanEnd >= m_belt.spanStart) {
        QColor zone = kSpan;
        zone.setAlphaF(0.35);
        painter.fillRect(QRectF(QPointF(xForFrame(m_belt.spanStart), ruler.bottom() - 4.0),
                                QPointF(xForFrame(m_belt.spanEnd), ruler.bottom() + 1.0)),
                         zone);
    }
    const int major = tickStep(70);
    int minor = 0;
    for (const int divisor : {10, 5, 6, 4, 3, 2})
        if (major % divisor == 0 && major / divisor * m_pixelsPerFrame >= 7) {
            minor = major / divisor;
            break;
        }
    const int firstVisible = std::max(0, int(std::floor(frameAtX(0))));
    const int lastVisible = std::min(last, int(std::ceil(frameAtX(width()))));
    QFont font = painter.font();
    font.setPointSizeF(std::max(6.5, font.pointSizeF() * 0.8));
    painter.setFont(font);
    if (minor > 0) {
        painter.setPen(QPen(minorTick, 1));
        for (int f = firstVisible - firstVisible % minor; f <= lastVisible; f += minor) {
            const double x = std::round(xForFrame(f)) + 0.5;
            painter.drawLine(QPointF(x, ruler.bottom() - 4), QPointF(x, ruler.bottom()));
        }
    }
    for (int f = firstVisible - firstVisible % major; f <= lastVisible; f += major) {
        const double x = std::round(xForFrame(f)) + 0.5;
        painter.setPen(QPen(tick, 1));
        painter.drawLine(QPointF(x, ruler.bottom() - 9), QPointF(x, ruler.bottom()));
        painter.drawText(QRectF(x + 3, ruler.top(), 80, ruler.height() - 8),
                         Qt::AlignLeft | Qt::AlignVCenter, timeLabel(f));
    }
    painter.setPen(QPen(pal.color(QPalette::Mid), 1));
    painter.drawLine(QPointF(ruler.left(), ruler.bottom() + 0.5),
                     QPointF(ruler.right() + 1, ruler.bottom() + 0.5));
}

void MotionBeltWidget::drawStrip(QPainter &painter, const QRect &strip)
{
    const QPalette &pal = palette();
    const QColor background = pal.color(QPalette::Base).darker(108);
    painter.fillRect(strip, background);
    if (m_belt.frameCount == 0) {
        painter.setPen(pal.color(QPalette::PlaceholderText));
        painter.drawText(strip, Qt::AlignCenter | Qt::TextWordWrap,
                         tr("Choose a matching clip or open a motion to see its Motion Belt"));
        return;
    }
    const double clipLeft = xForFrame(0) - 0.5 * m_pixelsPerFrame;
    const double clipRight = xForFrame(m_belt.frameCount - 1) + 0.5 * m_pixelsPerFrame;
    // The clip's body reaches past its first and last frames by half a thumbnail.
    const QRectF clip(
        QPointF(xForFrame(0) - margin() + 2, strip.top() + 2.0),
        QPointF(xForFrame(m_belt.frameCount - 1) + margin() - 2, strip.bottom() - 1.0));
    painter.fillRect(clip, background.lighter(104));
    const QRectF lane(QPointF(clipLeft, strip.bottom() - kLaneHeight - 1.0),
                      QPointF(clipRight, strip.bottom() - 1.0));
    painter.fillRect(lane, background.darker(106));

    // The part of the clip the search matched: a tint over the strip and a band in the lane.
    if (m_belt.spanStart >= 0 && m_belt.spanEnd >= m_belt.spanStart) {
        const double left = xForFrame(m_belt.spanStart), right = xForFrame(m_belt.spanEnd);
        QColor tint = kSpan;
        tint.setAlphaF(0.16);
        painter.fillRect(QRectF(QPointF(left, clip.top()), QPointF(right, lane.top())), tint);
        painter.fillRect(QRectF(QPointF(left, lane.top() + 3), QPointF(right, lane.bottom() - 3)),
                         kSpan);
        painter.setPen(QPen(kSpan.darker(115), 1.5));
        painter.drawLine(QPointF(left, clip.top()), QPointF(left, lane.bottom()));
        painter.drawLine(QPointF(right, clip.top()), QPointF(right, lane.bottom()));
    }

    // Key pose marks: every key pose, shown or not.
    painter.setPen(Qt::NoPen);
    for (const int frame : m_belt.frames) {
        const double x = xForFrame(frame);
        if (x < strip.left() - 6 || x > strip.right() + 6)
            continue;
        QPainterPath diamond;
        const double cy = lane.center().y(), r = 3.5;
        diamond.moveTo(x, cy - r);
        diamond.lineTo(x + r, cy);
        diamond.lineTo(x, cy + r);
        diamond.lineTo(x - r, cy);
        diamond.closeSubpath();
        painter.fillPath(diamond, pal.color(QPalette::WindowText).lighter(160));
    }

    // The thumbnails: cached images, or a placeholder while the worker renders them.
    // The pose the playhead is in: the last thumbnail shown at or before it.
    int current = -1;
    for (const int k : m_shown)
        if (m_belt.frames[size_t(k)] <= m_playhead)
            current = k;
    QFont font = painter.font();
    font.setPointSizeF(std::max(6.0, font.pointSizeF() * 0.75));
    painter.setFont(font);
    for (const int k : m_shown) {
        const QRect rect = thumbnailRect(k);
        if (rect.isEmpty())
            continue;
        const QRectF card = QRectF(rect).adjusted(0.5, 0.5, -0.5, -0.5);
        const QString key = cacheKey(k);
        const QImage *image = m_cache.object(key);
        painter.setBrush(image ? kCard : kCard.darker(103));
        // The pose the playhead is in has a red frame, a matched pose an amber one.
        const int frame = m_belt.frames[size_t(k)];
        const bool matched = frame >= m_belt.spanStart && frame <= m_belt.spanEnd;
        if (k == current)
            painter.setPen(QPen(kPlayhead, 1.5));
        else if (matched)
            painter.setPen(QPen(kSpan, 2));
        else
            painter.setPen(QPen(image ? QColor(0, 0, 0, 60) : QColor(0, 0, 0, 30), 1,
                                image ? Qt::SolidLine : Qt::DashLine));
        painter.drawRoundedRect(card, 3, 3);
        if (image)
            painter.drawImage(rect.topLeft(), *image);
        else
            requestThumbnail(k, key);
        painter.setPen(QColor(0, 0, 0, 110));
        painter.drawText(card.adjusted(3, 1, -3, -1), Qt::AlignLeft | Qt::AlignBottom,
                         QString::number(m_belt.frames[size_t(k)]));
        // A tick from the card down to its frame in the lane.
        const double x = xForFrame(m_belt.frames[size_t(k)]);
        painter.setPen(QPen(QColor(0, 0, 0, 45), 1));
        painter.drawLine(QPointF(x, card.bottom() + 1), QPointF(x, lane.top() + 1));
    }
    painter.setBrush(Qt::NoBrush);
}

void MotionBeltWidget::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QRect ruler = rulerRect(), strip = stripRect();
    painter.save();
    drawStrip(painter, strip);
    painter.restore();
    painter.save();
    drawRuler(painter, ruler);
    painter.restore();
    if (m_belt.frameCount == 0)
        return;

    // The selection, over ruler and strip.
    if (hasSelection()) {
        const double left = xForFrame(m_selFirst) - 0.5 * m_pixelsPerFrame;
        const double right = xForFrame(m_selLast) + 0.5 * m_pixelsPerFrame;
        QColor fill = kSelection;
        fill.setAlphaF(0.22);
        painter.fillRect(QRectF(QPointF(left, strip.top()), QPointF(right, strip.bottom() + 1.0)),
                         fill);
        fill.setAlphaF(0.55);
        painter.fillRect(QRectF(QPointF(left, ruler.top()), QPointF(right, ruler.top() + 4.0)),
                         fill);
        painter.setPen(QPen(kSelection, 1.5));
        painter.drawLine(QPointF(left, ruler.top()), QPointF(left, strip.bottom()));
        painter.drawLine(QPointF(right, ruler.top()), QPointF(right, strip.bottom()));
    }

    // The playhead: a line through ruler and strip, a handle with the frame number on the ruler.
    const double x = std::round(xForFrame(m_playhead)) + 0.5;
    painter.setPen(QPen(kPlayhead, 1.5));
    painter.drawLine(QPointF(x, ruler.top() + 2), QPointF(x, strip.bottom()));
    const QString label = QString::number(m_playhead);
    const QFontMetrics metrics(painter.font());
    const double w = metrics.horizontalAdvance(label) + 10;
    const QRectF badge(x - w / 2, ruler.top() + 2, w, ruler.height() - 9);
    QPainterPath handle;
    handle.addRoundedRect(badge, 3, 3);
    handle.moveTo(x - 4, badge.bottom() - 0.5);
    handle.lineTo(x, badge.bottom() + 5);
    handle.lineTo(x + 4, badge.bottom() - 0.5);
    handle.closeSubpath();
    painter.setPen(Qt::NoPen);
    painter.fillPath(handle.simplified(), kPlayhead);
    painter.setPen(Qt::white);
    painter.drawText(badge, Qt::AlignCenter, label);
}

} // namespace ms
