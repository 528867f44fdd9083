#pragma once

#include "MotionBeltPainter.h"

#include <QStyledItemDelegate>

namespace ms {

// Draws a clip's Motion Belt under its text in a list row: the key poses as stick figures
// along the clip's timeline, each seen from the side that shows it best (MotionBeltPainter),
// the matched span shaded. The row's BeltRole holds the MotionBelt and its SummaryRole, when
// there is one, the text (ModelRoles.h). Poses are a few dozen lines each, so they are drawn
// as the row is painted, not rendered ahead.
class MotionBeltDelegate : public QStyledItemDelegate
{
    Q_OBJECT
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    // The belt strip's height in a row (the "thumbnail size" setting).
    int beltHeight() const { return m_beltHeight; }
    void setBeltHeight(int height);
    // Where the belt is drawn in a row's rectangle.
    QRectF beltArea(const QRect &row) const;

    void paint(QPainter *painter, const QStyleOptionViewItem &option,
               const QModelIndex &index) const override;
    QSize sizeHint(const QStyleOptionViewItem &option, const QModelIndex &index) const override;

protected:
    void initStyleOption(QStyleOptionViewItem *option, const QModelIndex &index) const override;

private:
    int m_beltHeight = 64;
};

} // namespace ms
