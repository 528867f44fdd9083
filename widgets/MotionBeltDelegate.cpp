#include "MotionBeltDelegate.h"

#include "models/ModelRoles.h"

#include <QAbstractItemView>
#include <QHelpEvent>
#include <QPainter>
#include <QToolTip>

namespace ms {

namespace {

constexpr int kTextHeight = 34; // two lines of the row's text above the belt

// The models' summaries read "1. name  [label]\ncost …": a long name and its label on one
// line left the name elided in the middle. The label moves to the front of the second line.
QString relaid(const QString &summary)
{
    QStringList lines = summary.split(u'\n');
    QString &first = lines.front();
    const qsizetype label = first.lastIndexOf(u"  ["_qs);
    if (lines.size() < 2 || label <= 0 || !first.endsWith(u']'))
        return summary;
    lines[1].prepend(first.mid(label + 2) + u"  "_qs);
    first.truncate(label);
    return lines.join(u'\n');
}

} // namespace

QString MotionBeltDelegate::rowText(const QModelIndex &index)
{
    const QVariant summary = index.data(SummaryRole);
    if (!summary.isValid())
        return index.data(Qt::DisplayRole).toString();
    // Line breaks as a view draws them.
    return relaid(summary.toString()).replace(u'\n', QChar::LineSeparator);
}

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
    if (index.data(SummaryRole).isValid())
        option->text = rowText(index);
}

bool MotionBeltDelegate::helpEvent(QHelpEvent *event, QAbstractItemView *view,
                                   const QStyleOptionViewItem &option, const QModelIndex &index)
{
    // However narrow the list, the whole name (and the rest of the summary) can be read.
    if (event->type() == QEvent::ToolTip && index.isValid() && index.data(SummaryRole).isValid()) {
        QString tip = index.data(SummaryRole).toString();
        if (const QString own = index.data(Qt::ToolTipRole).toString(); !own.isEmpty())
            tip += u'\n' + own; // the model's (the clip's file)
        QToolTip::showText(event->globalPos(), tip, view, view->visualRect(index));
        return true;
    }
    return QStyledItemDelegate::helpEvent(event, view, option, index);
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
