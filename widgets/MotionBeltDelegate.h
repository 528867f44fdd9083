#pragma once

#include "MotionBeltPainter.h"

#include <QStyledItemDelegate>

namespace ms {

// Draws a clip's Motion Belt under its text in a list row: the key poses as stick figures
// along the clip's timeline, each seen from the side that shows it best (MotionBeltPainter),
// the matched span shaded. The row's Qt::UserRole holds the MotionBelt. Poses are a few dozen
// lines each, so they are drawn as the row is painted, not rendered ahead.
class MotionBeltDelegate : public QStyledItemDelegate
{
    Q_OBJECT
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    void paint(QPainter *painter, const QStyleOptionViewItem &option,
               const QModelIndex &index) const override;
    QSize sizeHint(const QStyleOptionViewItem &option, const QModelIndex &index) const override;
};

} // namespace ms
