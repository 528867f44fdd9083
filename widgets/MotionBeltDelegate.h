#pragma once

#include "MotionBeltPainter.h"

#include <QStyledItemDelegate>

namespace ms {

// Draws a clip's Motion Belt under its text in a list row: the key poses as stick figures
// along the clip's timeline, each seen from the side that shows it best (MotionBeltPainter),
// the matched span shaded. The row's BeltRole holds the MotionBelt and its SummaryRole, when
// there is one, the text (ModelRoles.h), laid out so that the clip's name has a line of its
// own (its label goes before the second line) and its tooltip is the whole summary. Poses are
// a few dozen lines each, so they are drawn as the row is painted, not rendered ahead.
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
    bool helpEvent(QHelpEvent *event, QAbstractItemView *view, const QStyleOptionViewItem &option,
                   const QModelIndex &index) override;

    // A row's text as drawn: "1. name" on the first line, "[label]  cost …" on the second.
    static QString rowText(const QModelIndex &index);

protected:
    void initStyleOption(QStyleOptionViewItem *option, const QModelIndex &index) const override;

private:
    int m_beltHeight = 64;
};

} // namespace ms
