#pragma once

#include "humanoid/StickFigure.h"

#include <QMetaType>
#include <QStyledItemDelegate>

#include <vector>

namespace ms {

// What a Motion Belt shows of a clip: its key poses (body frame) at their frames, and the part
// of the clip that matched the sketch.
struct MotionBelt
{
    std::vector<StickPose> poses;
    std::vector<int> frames;
    int frameCount = 0;
    int spanStart = -1, spanEnd = -1; // the matched frames; -1: none
};

// Draws a clip's Motion Belt under its text in a list row: the key poses as stick figures
// along the clip's timeline, each seen from the side that shows it best (the view in which
// its limbs spread the most, as Motion Belts choose), the matched span shaded. The row's
// Qt::UserRole holds the MotionBelt. Poses are a few dozen lines each, so they are drawn as
// the row is painted, not rendered ahead.
class MotionBeltDelegate : public QStyledItemDelegate
{
    Q_OBJECT
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    void paint(QPainter *painter, const QStyleOptionViewItem &option,
               const QModelIndex &index) const override;
    QSize sizeHint(const QStyleOptionViewItem &option, const QModelIndex &index) const override;

    // The yaw (radians) from which a body-frame pose shows most of itself.
    static double bestView(const StickPose &pose);
};

} // namespace ms

Q_DECLARE_METATYPE(ms::MotionBelt)
