#pragma once

#include "models/FrameReference.h"

#include <QListView>

class QMenu;

namespace ms {

class MotionBeltDelegate;

// A list of clips drawn as Motion Belts (the search results, the database browser) over a
// model with the roles of ModelRoles.h. A key pose can be dragged out of a row's belt
// (FrameReference's mime type: the pose under the cursor) or chosen with the context menu's
// "Use This Pose as Keyframe" (the pose under the cursor, or the row's own frame when the menu
// comes from the keyboard).
class ClipListView : public QListView
{
    Q_OBJECT
public:
    explicit ClipListView(QWidget *parent = nullptr);

    MotionBeltDelegate *beltDelegate() const { return m_delegate; }
    // The rows' belt height (the "thumbnail size" setting); the current row stays.
    void setBeltHeight(int height);
    // The frame of a row at a position in the viewport: the key pose drawn nearest to it when
    // it is over the row's belt, else the row's FrameRole.
    std::optional<FrameReference> frameAt(const QPoint &viewportPos) const;

signals:
    // The user asked for a clip's pose as a storyboard keyframe.
    void poseRequested(const ms::FrameReference &frame);
    // A row's context menu is about to open: entries of the window's can be added to it.
    void contextMenuAboutToShow(QMenu *menu, const QModelIndex &index);

protected:
    void mousePressEvent(QMouseEvent *event) override;
    void startDrag(Qt::DropActions supportedActions) override;
    void contextMenuEvent(QContextMenuEvent *event) override;

private:
    std::optional<FrameReference> frameOf(const QModelIndex &index, const QPoint &viewportPos,
                                          bool pointed) const;
    MotionBeltDelegate *m_delegate;
    QPoint m_pressPos;
};

} // namespace ms
