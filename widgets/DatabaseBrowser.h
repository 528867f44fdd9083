#pragma once

#include "models/FrameReference.h"

#include <QPersistentModelIndex>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QTimer;
class QToolButton;

namespace ms {

class ClipFilterModel;
class ClipListView;
class MotionLibraryModel;

// Every clip of the open database as a list of Motion Belts with name, label and duration: a
// filter field (words of the name or label), a sort key and order. Choosing a clip asks for
// its preview; its key poses drag into the storyboard (ClipListView). Resting the mouse on a
// row for a moment (kHoverDwellMs) asks for a passing preview of that clip, the selection
// untouched; leaving the rows (or the list) ends it, and the owner shows again what it did.
// Rows scrolled under a still mouse count as rows it moved to.
class DatabaseBrowser : public QWidget
{
    Q_OBJECT
public:
    explicit DatabaseBrowser(MotionLibraryModel *library, QWidget *parent = nullptr);

    ClipListView *view() const { return m_view; }
    ClipFilterModel *proxy() const { return m_proxy; }
    QLineEdit *filterField() const { return m_filter; }
    // Sorts by a MotionLibraryModel column.
    void sortBy(int column, Qt::SortOrder order = Qt::AscendingOrder);

    static constexpr int kHoverDwellMs = 400;
    // The clip being previewed on hover, or -1.
    int hoverPreview() const { return m_previewing; }

signals:
    // The clip (an index into the database) the user chose in the list, or clicked again.
    void clipChosen(int motion);
    void poseRequested(const ms::FrameReference &frame);
    // The mouse rested on the row of clip `motion` (not the chosen one): preview it.
    void hoverPreviewRequested(int motion);
    // The mouse left the previewed row: show what was shown before.
    void hoverPreviewEnded();

protected:
    void changeEvent(QEvent *event) override;                   // LanguageChange: retranslateUi()
    bool eventFilter(QObject *watched, QEvent *event) override; // the list's hover

private:
    void retranslateUi();
    void updateCount();
    void hoverAt(const QPoint &viewportPos);
    void endHoverPreview();

    bool m_pressedOnChosen = false; // the mouse went down on the current row
    MotionLibraryModel *m_library;
    ClipFilterModel *m_proxy;
    ClipListView *m_view;
    QLineEdit *m_filter;
    QComboBox *m_sortKey;
    QToolButton *m_order;
    QLabel *m_count;
    QTimer *m_dwell;
    QPersistentModelIndex m_hovered; // the row under the mouse
    QPoint m_mouse{-1, -1};          // where it is in the viewport, while it is there
    int m_previewing = -1;
};

} // namespace ms
