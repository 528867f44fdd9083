#include "MotionBeltDelegate.h"

#include "models/ModelRoles.h"

#include <QPainter>

namespace ms {

namespace {

constexpr int kTextHeight = 34; // two lines of the row's text above the belt

} // namespace

void MotionBeltDelegate::setBeltHeight(int height)
{
    m_beltHeight = std::clamp(height, 24, 256);
}

QRectF MotionBeltDelegate::beltArea(const QRect &row) const
{
    return {row.left() + 6.0, row.bottom() - m_beltHeight + 2.0, row.width() - 12.0,
            m_beltHeight - 6.0};
}

void MotionBeltDelegate::initStyleOption(QStyleOptionViewItem *option,
                                         const QModelIndex &index) const
{
    QStyledItemDelegate::initStyleOption(option, index);
    const QVariant summary = index.data(SummaryRole);
    if (summary.isValid())
        option->text = displayText(summary, option->locale); // line breaks as the view shows them
}

QSize MotionBeltDelegate::sizeHint(const QStyleOptionViewItem &option,
                                   const QModelIndex &index) const
{
    QSize size = QStyledItemDelegate::sizeHint(option, index);
    if (index.data(BeltRole).canConvert<MotionBelt>())
        size.setHeight(std::max(size.height(), kTextHeight) + m_beltHeight);
    return size;
}

void MotionBeltDelegate::paint(QPainter *painter, const QStyleOptionViewItem &option,
                               const QModelIndex &index) const
{
    const QVariant data = index.data(BeltRole);
    if (!data.canConvert<MotionBelt>()) {
        QStyledItemDelegate::paint(painter, option, index);
        return;
    }
    QStyleOptionViewItem text = option;
    text.rect.setHeight(option.rect.height() - m_beltHeight);
    QStyledItemDelegate::paint(painter, text, index);
    MotionBeltPainter::drawBelt(*painter, data.value<MotionBelt>(), beltArea(option.rect));
}

} // namespace ms
