#include "gui/SegmentChoiceModel.h"

#include "database/MotionDatabase.h"
#include "gui/MainWindow.h"
#include "models/SegmentsModel.h"

#include <QFileInfo>

namespace ms {

SegmentChoiceModel::SegmentChoiceModel(SegmentsModel *segments, MainWindow *window)
    : QIdentityProxyModel(window), m_segments(segments), m_window(window)
{
    setSourceModel(segments);
}

QVariant SegmentChoiceModel::data(const QModelIndex &index, int role) const
{
    const QVariant title = QIdentityProxyModel::data(index, role);
    const std::vector<SearchResult> &results = m_segments->results(index.row());
    if (role != Qt::DisplayRole || results.empty() || !m_window->database())
        return title;
    // The window's words: the title is part of its search panel (and its translations).
    return MainWindow::tr("%1 · %n clip(s), best %2", nullptr, int(results.size()))
        .arg(title.toString(), QFileInfo(m_window->database()->motion(results.front().motion).path)
                                   .completeBaseName());
}

void SegmentChoiceModel::refreshText()
{
    if (rowCount() > 0)
        emit dataChanged(index(0, 0), index(rowCount() - 1, 0), {Qt::DisplayRole});
}

} // namespace ms
