#include "SketchPoseView.h"

#include "SidePalette.h"
#include "sketch/SketchRecognizer.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

SketchPoseView::SketchPoseView(QWidget *parent) : QWidget(parent)
{
    setMinimumSize(160, 150);
}

void SketchPoseView::setComparison(const SketchComparison &comparison)
{
    m_comparison = comparison;
    m_figure = comparison.joints;
    if (!m_figure && !comparison.strokes.empty())
        if (Result<RecognizedFigure> figure = SketchRecognizer::recognize(comparison.strokes))
            m_figure = figure->joints;
    update();
}

void SketchPoseView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), QColor(236, 234, 228)); // paper, as on the storyboard
    painter.setPen(QPen(QColor(0, 0, 0, 40), 1));
    painter.drawLine(width() - 1, 0, width() - 1, height());

    // Fit whatever was drawn (strokes and figure) with a margin, keeping its proportions.
    QRectF bounds;
    const auto grow = [&bounds](const Eigen::Vector2d &p) {
        bounds = bounds.isNull() ? QRectF(p.x(), p.y(), 1e-6, 1e-6)
                                 : bounds.united(QRectF(p.x(), p.y(), 1e-6, 1e-6));
    };
    for (const Stroke &stroke : m_comparison.strokes)
        for (const StrokePoint &point : stroke.points)
            grow(point.position);
    if (m_figure)
        for (const Eigen::Vector2d &p : *m_figure)
            grow(p);
    const QRectF area = QRectF(rect()).adjusted(16, 34, -16, -16);
    if (bounds.isNull() || area.width() <= 0 || area.height() <= 0) {
        painter.setPen(QColor(110, 110, 110));
        painter.drawText(rect(), Qt::AlignCenter, tr("No sketch for this pose"));
        return;
    }
    const double scale = std::min(area.width() / std::max(1.0, bounds.width()),
                                  area.height() / std::max(1.0, bounds.height()));
    const QPointF offset = area.center() - bounds.center() * scale;
    const auto map = [&](const Eigen::Vector2d &p) {
        return QPointF(p.x(), p.y()) * scale + offset;
    };

    painter.setPen(QPen(QColor(70, 70, 75), 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    for (const Stroke &stroke : m_comparison.strokes) {
        QPainterPath path;
        for (size_t i = 0; i < stroke.points.size(); ++i)
            i == 0 ? path.moveTo(map(stroke.points[i].position))
                   : path.lineTo(map(stroke.points[i].position));
        painter.drawPath(path);
    }
    if (m_figure) {
        const SketchJoints &j = *m_figure;
        for (const auto &[from, to] : kSketchBones) {
            QColor translucent = SidePalette::of(sideOf(to), Ground::Paper);
            translucent.setAlpha(170);
            painter.setPen(QPen(translucent, 5, Qt::SolidLine, Qt::RoundCap));
            painter.drawLine(map(j[size_t(toIndex(from))]), map(j[size_t(toIndex(to))]));
        }
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(40, 40, 45));
        for (StickJoint joint : kSketchJoints)
            painter.drawEllipse(map(j[size_t(toIndex(joint))]), 3, 3);
    }
    painter.setPen(QColor(60, 60, 64));
    const QString caption = m_comparison.caption.isEmpty() ? tr("Sketch") : m_comparison.caption;
    painter.drawText(rect().adjusted(10, 8, -10, -8), Qt::AlignTop | Qt::AlignLeft,
                     tr("%1 · read from yaw %2°, pitch %3°")
                         .arg(caption)
                         .arg(std::lround(m_comparison.yaw * 180 / std::numbers::pi))
                         .arg(std::lround(m_comparison.pitch * 180 / std::numbers::pi)));
}

} // namespace ms
