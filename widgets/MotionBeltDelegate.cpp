#include "MotionBeltDelegate.h"

#include <QPainter>

namespace ms {

namespace {

constexpr int kTextHeight = 34; // two lines of the row's text above the belt
constexpr int kBeltHeight = 64;

} // namespace

QSize MotionBeltDelegate::sizeHint(const QStyleOptionViewItem &option,
                                   const QModelIndex &index) const
{
    QSize size = QStyledItemDelegate::sizeHint(option, index);
    if (index.data(Qt::UserRole).canConvert<MotionBelt>())
        size.setHeight(std::max(size.height(), kTextHeight) + kBeltHeight);
    return size;
}

void MotionBeltDelegate::paint(QPainter *painter, const QStyleOptionViewItem &option,
                               const QModelIndex &index) const
{
    const QVariant data = index.data(Qt::UserRole);
    if (!data.canConvert<MotionBelt>()) {
        QStyledItemDelegate::paint(painter, option, index);
        return;
    }
    QStyleOptionViewItem text = option;
    text.rect.setHeight(option.rect.height() - kBeltHeight);
    QStyledItemDelegate::paint(painter, text, index);
    const QRectF area(option.rect.left() + 6, option.rect.bottom() - kBeltHeight + 2,
                      option.rect.width() - 12, kBeltHeight - 6);
    MotionBeltPainter::drawBelt(*painter, data.value<MotionBelt>(), area);
}

} // namespace ms
