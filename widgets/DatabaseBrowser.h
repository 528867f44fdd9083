#pragma once

#include "models/FrameReference.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QToolButton;

namespace ms {

class ClipFilterModel;
class ClipListView;
class MotionLibraryModel;

// Every clip of the open database as a list of Motion Belts with name, label and duration: a
// filter field (words of the name or label), a sort key and order. Choosing a clip asks for
// its preview; its key poses drag into the storyboard (ClipListView).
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

signals:
    // The clip (an index into the database) the user chose in the list.
    void clipChosen(int motion);
    void poseRequested(const ms::FrameReference &frame);

protected:
    void changeEvent(QEvent *event) override; // LanguageChange: retranslateUi()

private:
    void retranslateUi();
    void updateCount();

    MotionLibraryModel *m_library;
    ClipFilterModel *m_proxy;
    ClipListView *m_view;
    QLineEdit *m_filter;
    QComboBox *m_sortKey;
    QToolButton *m_order;
    QLabel *m_count;
};

} // namespace ms
