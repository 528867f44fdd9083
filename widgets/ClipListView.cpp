#include "ClipListView.h"

#include "MotionBeltDelegate.h"
#include "models/FrameNumbering.h"
#include "models/ModelRoles.h"

#include <QContextMenuEvent>
#include <QDrag>
#include <QMenu>
#include <QMimeData>
#include <QPainter>

namespace ms {

ClipListView::ClipListView(QWidget *parent)
    : QListView(parent), m_delegate(new MotionBeltDelegate(this))
{
    setItemDelegate(m_delegate);
    setUniformItemSizes(true); // thousands of rows of one height: no measuring each
    setDragEnabled(true);
    setDragDropMode(QAbstractItemView::DragOnly);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setVerticalScrollMode(QAbstractItemView::ScrollPerPixel);
    // Rows are as wide as the list: long names are elided, the belt fits the width.
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setTextElideMode(Qt::ElideMiddle);
}

void ClipListView::setBeltHeight(int height)
{
    if (height == m_delegate->beltHeight())
        return;
    m_delegate->setBeltHeight(height);
    // Rows of uniform size keep their measured size until the view is reset.
    const QPersistentModelIndex current = currentIndex();
    reset();
    if (current.isValid() && selectionModel()) {
        const QSignalBlocker blocker(selectionModel());
        setCurrentIndex(current);
    }
}

std::optional<FrameReference> ClipListView::frameOf(const QModelIndex &index,
                                                    const QPoint &viewportPos, bool pointed) const
{
    if (!index.isValid() || index.data(PathRole).toString().isEmpty())
        return std::nullopt;
    FrameReference frame{index.data(FolderRole).toString(), index.data(PathRole).toString(),
                         index.data(TakeRole).toInt(), index.data(FrameRole).toInt()};
    const QRectF belt = m_delegate->beltArea(visualRect(index));
    const QVariant beltData = index.data(BeltRole);
    if (pointed && beltData.canConvert<MotionBelt>() && belt.contains(viewportPos)) {
        const MotionBelt b = beltData.value<MotionBelt>();
        const int k = MotionBeltPainter::keyPoseAt(b, belt, viewportPos.x());
        if (k >= 0)
            frame.frame = b.frames[size_t(k)];
    }
    return frame;
}

std::optional<FrameReference> ClipListView::frameAt(const QPoint &viewportPos) const
{
    return frameOf(indexAt(viewportPos), viewportPos, true);
}

void ClipListView::mousePressEvent(QMouseEvent *event)
{
    m_pressPos = event->position().toPoint();
    QListView::mousePressEvent(event);
}

void ClipListView::startDrag(Qt::DropActions supportedActions)
{
    const std::optional<FrameReference> frame = frameAt(m_pressPos);
    if (!frame) {
        QListView::startDrag(supportedActions);
        return;
    }
    auto *drag = new QDrag(this);
    drag->setMimeData(frame->toMimeData());
    // The pose being carried, so the user sees what will land in the storyboard.
    const QVariant belt = indexAt(m_pressPos).data(BeltRole);
    if (belt.canConvert<MotionBelt>()) {
        const MotionBelt b = belt.value<MotionBelt>();
        const auto k = std::find(b.frames.begin(), b.frames.end(), frame->frame);
        if (k != b.frames.end()) {
            const QImage image = MotionBeltPainter::renderPose(
                b.poses[size_t(k - b.frames.begin())], QSize(48, 64), devicePixelRatioF());
            drag->setPixmap(QPixmap::fromImage(image));
            drag->setHotSpot(QPoint(24, 32));
        }
    }
    drag->exec(Qt::CopyAction, Qt::CopyAction);
}

void ClipListView::contextMenuEvent(QContextMenuEvent *event)
{
    const bool pointed = event->reason() == QContextMenuEvent::Mouse;
    const QModelIndex index = pointed ? indexAt(event->pos()) : currentIndex();
    const std::optional<FrameReference> frame = frameOf(index, event->pos(), pointed);
    if (!frame)
        return;
    QMenu menu(this);
    menu.addAction(
        tr("&Use This Pose as Keyframe (frame %1)").arg(FrameNumbering::text(frame->frame)), this,
        [this, f = *frame] { emit poseRequested(f); });
    emit contextMenuAboutToShow(&menu, index);
    const QPoint at =
        pointed ? event->globalPos() : viewport()->mapToGlobal(visualRect(index).center());
    menu.exec(at);
}

} // namespace ms
