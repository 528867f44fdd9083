#include "DatabaseBrowser.h"

#include "ClipListView.h"
#include "models/ClipFilterModel.h"
#include "models/ModelRoles.h"
#include "models/MotionLibraryModel.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QScrollBar>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

namespace ms {

DatabaseBrowser::DatabaseBrowser(MotionLibraryModel *library, QWidget *parent)
    : QWidget(parent), m_library(library), m_proxy(new ClipFilterModel(this)),
      m_view(new ClipListView(this)), m_filter(new QLineEdit(this)), m_sortKey(new QComboBox(this)),
      m_order(new QToolButton(this)), m_count(new QLabel(this)), m_dwell(new QTimer(this))
{
    m_proxy->setSourceModel(library);
    m_proxy->setFilterColumns(MotionLibraryModel::Name, MotionLibraryModel::Label);
    m_view->setModel(m_proxy);
    m_filter->setClearButtonEnabled(true);
    for (int c : {MotionLibraryModel::Name, MotionLibraryModel::Label, MotionLibraryModel::Duration,
                  MotionLibraryModel::Frames, MotionLibraryModel::Fps, MotionLibraryModel::Path})
        m_sortKey->addItem(library->headerData(c, Qt::Horizontal).toString(), c);
    m_order->setCheckable(true);
    m_order->setAutoRaise(true);
    m_order->setText(QStringLiteral("↑"));
    retranslateUi();

    auto *bar = new QHBoxLayout;
    bar->addWidget(m_filter, 1);
    bar->addWidget(m_sortKey);
    bar->addWidget(m_order);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(bar);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_count);

    auto resort = [this] {
        m_order->setText(m_order->isChecked() ? QStringLiteral("↓") : QStringLiteral("↑"));
        m_proxy->sort(m_sortKey->currentData().toInt(),
                      m_order->isChecked() ? Qt::DescendingOrder : Qt::AscendingOrder);
    };
    connect(m_sortKey, &QComboBox::currentIndexChanged, this, resort);
    connect(m_order, &QToolButton::toggled, this, resort);
    connect(m_filter, &QLineEdit::textChanged, m_proxy, &ClipFilterModel::setFilterText);
    connect(m_view->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex &current) {
                m_dwell->stop();
                m_previewing = -1; // the chosen clip replaces whatever was previewed
                if (current.isValid())
                    emit clipChosen(current.data(MotionIndexRole).toInt());
            });
    // A click on the chosen clip again shows it again (after another motion was shown, or to
    // play it from its start): the current row does not change, so it needs saying.
    connect(m_view, &QAbstractItemView::clicked, this, [this](const QModelIndex &index) {
        if (std::exchange(m_pressedOnChosen, false) && index.isValid())
            emit clipChosen(index.data(MotionIndexRole).toInt());
    });
    m_view->setMouseTracking(true);
    m_view->viewport()->installEventFilter(this);
    m_dwell->setSingleShot(true);
    m_dwell->setInterval(kHoverDwellMs);
    connect(m_dwell, &QTimer::timeout, this, [this] {
        if (!m_hovered.isValid())
            return;
        if (m_hovered == m_view->currentIndex()) {
            endHoverPreview(); // the chosen clip is the one to see
            return;
        }
        m_previewing = m_hovered.data(MotionIndexRole).toInt();
        emit hoverPreviewRequested(m_previewing);
    });
    // Scrolled by the wheel or the keys under a still mouse, another row is under it: the
    // preview follows that one (or ends over the chosen row or below the last).
    connect(m_view->verticalScrollBar(), &QScrollBar::valueChanged, this, [this] {
        if (m_mouse.x() >= 0)
            hoverAt(m_mouse);
    });
    // Rows that move under a still mouse by a sort or a filter are not hovered on purpose.
    connect(m_proxy, &QAbstractItemModel::layoutChanged, this, [this] { hoverAt({-1, -1}); });
    connect(m_proxy, &QAbstractItemModel::modelReset, this, [this] { hoverAt({-1, -1}); });
    connect(m_view, &ClipListView::poseRequested, this, &DatabaseBrowser::poseRequested);
    connect(m_proxy, &QAbstractItemModel::modelReset, this, &DatabaseBrowser::updateCount);
    connect(m_proxy, &QAbstractItemModel::rowsInserted, this, &DatabaseBrowser::updateCount);
    connect(m_proxy, &QAbstractItemModel::rowsRemoved, this, &DatabaseBrowser::updateCount);
    resort();
    updateCount();
}

void DatabaseBrowser::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        updateCount();
    }
    QWidget::changeEvent(event);
}

bool DatabaseBrowser::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_view->viewport()) {
        switch (event->type()) {
        case QEvent::MouseMove:
            if (static_cast<QMouseEvent *>(event)->buttons() == Qt::NoButton) {
                m_mouse = static_cast<QMouseEvent *>(event)->position().toPoint();
                hoverAt(m_mouse);
            }
            break;
        case QEvent::MouseButtonPress: { // a choice or a drag, not a rest
            m_dwell->stop();
            const QModelIndex at =
                m_view->indexAt(static_cast<QMouseEvent *>(event)->position().toPoint());
            m_pressedOnChosen = at.isValid() && at == m_view->currentIndex();
            break;
        }
        case QEvent::Leave:
        case QEvent::Hide:
            m_mouse = {-1, -1};
            hoverAt(m_mouse);
            break;
        default:
            break;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void DatabaseBrowser::hoverAt(const QPoint &viewportPos)
{
    const QModelIndex index =
        viewportPos.x() < 0 ? QModelIndex() : m_view->indexAt(viewportPos).siblingAtColumn(0);
    if (!index.isValid()) {
        m_hovered = QPersistentModelIndex();
        m_dwell->stop();
        endHoverPreview();
        return;
    }
    if (index == m_hovered)
        return;
    m_hovered = index;
    m_dwell->start(); // another row: the preview follows once the mouse rests
}

void DatabaseBrowser::endHoverPreview()
{
    if (m_previewing < 0)
        return;
    m_previewing = -1;
    emit hoverPreviewEnded();
}

void DatabaseBrowser::retranslateUi()
{
    m_view->setToolTip(tr("Every clip of the database; choose one to preview it, drag a key "
                          "pose into the storyboard to search for it"));
    m_filter->setPlaceholderText(tr("Filter clips"));
    m_filter->setToolTip(tr("Clips whose name or label contains every word typed"));
    // The sort keys are the library's column titles, in the language now.
    m_library->refreshText();
    for (int i = 0; i < m_sortKey->count(); ++i)
        m_sortKey->setItemText(
            i, m_library->headerData(m_sortKey->itemData(i).toInt(), Qt::Horizontal).toString());
    m_sortKey->setToolTip(tr("Sort the clips by"));
    m_order->setToolTip(tr("Ascending or descending"));
}

void DatabaseBrowser::sortBy(int column, Qt::SortOrder order)
{
    const QSignalBlocker blocker(m_order);
    m_order->setChecked(order == Qt::DescendingOrder);
    const int index = m_sortKey->findData(column);
    if (index == m_sortKey->currentIndex() || index < 0) {
        m_order->setText(order == Qt::DescendingOrder ? QStringLiteral("↓") : QStringLiteral("↑"));
        m_proxy->sort(column, order);
    } else {
        m_sortKey->setCurrentIndex(index); // resorts
    }
}

void DatabaseBrowser::updateCount()
{
    const int all = m_library->rowCount();
    if (!m_library->database())
        m_count->setText(tr("No database open (File ▸ Open Database)"));
    else if (m_proxy->rowCount() == all)
        m_count->setText(tr("%n clip(s)", nullptr, all));
    else
        m_count->setText(tr("%1 of %n clip(s)", nullptr, all).arg(m_proxy->rowCount()));
}

} // namespace ms
