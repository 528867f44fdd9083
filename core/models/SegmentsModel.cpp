#include "models/SegmentsModel.h"

#include "models/ModelRoles.h"

namespace ms {

SegmentsModel::SegmentsModel(QObject *parent) : QAbstractListModel(parent) {}

void SegmentsModel::setSegments(const std::vector<std::vector<int>> &segments)
{
    const int wanted = std::max(1, int(segments.size()));
    const int have = int(m_rows.size());
    if (wanted > have) {
        beginInsertRows({}, have, wanted - 1);
        m_rows.resize(size_t(wanted));
        endInsertRows();
    } else if (wanted < have) {
        beginRemoveRows({}, wanted, have - 1);
        m_rows.resize(size_t(wanted));
        endRemoveRows();
    }
    for (int s = 0; s < wanted; ++s) {
        const std::vector<int> keyframes =
            s < int(segments.size()) ? segments[size_t(s)] : std::vector<int>();
        if (m_rows[size_t(s)].keyframes != keyframes) {
            m_rows[size_t(s)].keyframes = keyframes;
            emit dataChanged(index(s), index(s));
        }
    }
}

void SegmentsModel::setResults(int segment, std::vector<SearchResult> results)
{
    if (segment < 0)
        return;
    if (segment >= int(m_rows.size())) {
        beginInsertRows({}, int(m_rows.size()), segment);
        m_rows.resize(size_t(segment) + 1);
        endInsertRows();
    }
    m_rows[size_t(segment)].results = std::move(results);
    m_rows[size_t(segment)].searched = true;
    emit dataChanged(index(segment), index(segment));
}

void SegmentsModel::clearResults()
{
    for (Row &row : m_rows) {
        row.results.clear();
        row.searched = false;
    }
    if (!m_rows.empty())
        emit dataChanged(index(0), index(int(m_rows.size()) - 1));
}

int SegmentsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

QString SegmentsModel::title(int row) const
{
    const std::vector<int> &k = m_rows[size_t(row)].keyframes;
    if (k.empty())
        return tr("Segment %1").arg(row + 1);
    if (k.size() == 1)
        return tr("Segment %1: keyframe %2").arg(row + 1).arg(k.front() + 1);
    return tr("Segment %1: keyframes %2–%3").arg(row + 1).arg(k.front() + 1).arg(k.back() + 1);
}

QVariant SegmentsModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid))
        return {};
    const Row &row = m_rows[size_t(index.row())];
    switch (role) {
    case Qt::DisplayRole:
        return title(index.row());
    case Qt::ToolTipRole:
        return row.searched ? tr("%n matching clip(s)", nullptr, int(row.results.size()))
                            : tr("Not searched yet");
    case KeyframesRole: {
        QVariantList keyframes;
        for (int k : row.keyframes)
            keyframes << k;
        return keyframes;
    }
    case ResultCountRole:
        return int(row.results.size());
    default:
        return {};
    }
}

} // namespace ms
