#include "gui/SegmentChoiceModel.h"

#include "database/MotionDatabase.h"
#include "models/SegmentsModel.h"

#include <QFileInfo>

namespace ms {

SegmentChoiceModel::SegmentChoiceModel(SegmentsModel *segments, QObject *parent)
    : QIdentityProxyModel(parent), m_segments(segments)
{
    setSourceModel(segments);
}

void SegmentChoiceModel::setDatabase(std::shared_ptr<const MotionDatabase> database)
{
    m_database = std::move(database);
    refreshText();
}

QVariant SegmentChoiceModel::data(const QModelIndex &index, int role) const
{
    const bool withBest = role == kWithBestRole || role == Qt::ToolTipRole;
    const QVariant title = QIdentityProxyModel::data(index, withBest ? Qt::DisplayRole : role);
    if (!index.isValid() || index.row() >= m_segments->rowCount())
        return title;
    const std::vector<SearchResult> &results = m_segments->results(index.row());
    if ((role != Qt::DisplayRole && !withBest) || results.empty() || !m_database ||
        results.front().motion >= m_database->motionCount())
        return title;
    if (!withBest)
        return tr("%1 · %n clip(s)", nullptr, int(results.size())).arg(title.toString());
    return tr("%1 · %n clip(s), best %2", nullptr, int(results.size()))
        .arg(title.toString(),
             QFileInfo(m_database->motion(results.front().motion).path).completeBaseName());
}

void SegmentChoiceModel::refreshText()
{
    if (rowCount() > 0)
        emit dataChanged(index(0, 0), index(rowCount() - 1, 0),
                         {Qt::DisplayRole, Qt::ToolTipRole, kWithBestRole});
}

} // namespace ms
