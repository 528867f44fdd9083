#include "MotionBeltLayout.h"

#include <QScrollBar>
#include <QWidget>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ms {

namespace {

constexpr int kRulerHeight = 24;
constexpr int kStripPadding = 6;
constexpr int kThumbnailGap = 4;

} // namespace

MotionBeltLayout::MotionBeltLayout(const MotionBelt &belt, const QWidget &view,
                                   const QScrollBar &scrollBar)
    : m_belt(belt), m_view(view), m_scrollBar(scrollBar)
{
}

QRect MotionBeltLayout::rulerRect() const
{
    return {0, 0, m_view.width(), kRulerHeight};
}

QRect MotionBeltLayout::stripRect() const
{
    const int bottom = m_view.height() - m_scrollBar.sizeHint().height();
    return {0, kRulerHeight, m_view.width(), std::max(0, bottom - kRulerHeight)};
}

QSize MotionBeltLayout::thumbnailSize() const
{
    const int h = std::max(16, stripRect().height() - 2 * kStripPadding - kLaneHeight);
    return {int(std::lround(h * 0.72)), h};
}

double MotionBeltLayout::margin() const
{
    return thumbnailSize().width() / 2.0 + kStripPadding;
}

double MotionBeltLayout::minimumPixelsPerFrame() const
{
    const double span = std::max(1, m_belt.frameCount - 1);
    return std::min(maximumPixelsPerFrame(),
                    std::max(1e-3, (m_view.width() - 2 * margin()) / span));
}

void MotionBeltLayout::zoomAt(double pixelsPerFrame, double x)
{
    const double frame = frameAtX(x);
    m_pixelsPerFrame = std::clamp(pixelsPerFrame, minimumPixelsPerFrame(), maximumPixelsPerFrame());
    m_fit = m_pixelsPerFrame <= minimumPixelsPerFrame() * 1.0001;
    m_offset = margin() + frame * m_pixelsPerFrame - x;
    layoutThumbnails();
}

void MotionBeltLayout::zoomToFit()
{
    m_pixelsPerFrame = minimumPixelsPerFrame();
    m_fit = true;
    m_offset = 0;
    layoutThumbnails();
}

void MotionBeltLayout::followWidth()
{
    if (m_fit)
        m_pixelsPerFrame = minimumPixelsPerFrame();
    else
        m_pixelsPerFrame = std::max(m_pixelsPerFrame, minimumPixelsPerFrame());
    layoutThumbnails();
}

int MotionBeltLayout::scrollRange() const
{
    const double content = 2 * margin() + std::max(0, m_belt.frameCount - 1) * m_pixelsPerFrame;
    return std::max(0, int(std::ceil(content - m_view.width())));
}

bool MotionBeltLayout::scrollToShow(int frame)
{
    const int width = m_view.width();
    const double x = xForFrame(frame);
    const double edge = std::min(40.0, width / 4.0);
    if (x < edge)
        m_offset -= edge - x + width * 0.1;
    else if (x > width - edge)
        m_offset += x - (width - edge) + width * 0.1;
    else
        return false;
    return true;
}

double MotionBeltLayout::xForFrame(double frame) const
{
    return margin() + frame * m_pixelsPerFrame - m_offset;
}

double MotionBeltLayout::frameAtX(double x) const
{
    return (x + m_offset - margin()) / m_pixelsPerFrame;
}

int MotionBeltLayout::frameAt(double x) const
{
    return std::clamp(int(std::lround(frameAtX(x))), 0, std::max(0, m_belt.frameCount - 1));
}

// The thumbnails that fit side by side at this zoom: the key poses of the matched span first,
// then the others from the first on, each kept when it overlaps none kept before. They do not
// depend on the scroll, so nothing pops in or out while scrolling.
void MotionBeltLayout::layoutThumbnails()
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

QRect MotionBeltLayout::thumbnailRect(int keyframe) const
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

int MotionBeltLayout::thumbnailAt(const QPoint &pos) const
{
    for (const int k : m_shown)
        if (thumbnailRect(k).contains(pos))
            return k;
    return -1;
}

} // namespace ms
