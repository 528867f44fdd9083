#include "models/ClipTableModel.h"

#include "database/MotionDatabase.h"
#include "models/FrameReference.h"
#include "models/ModelRoles.h"

#include <QDir>

namespace ms {

QVariant ClipTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation == Qt::Horizontal && role == Qt::DisplayRole && section >= 0 &&
        section < m_titles.size())
        return m_titles[section];
    return QAbstractTableModel::headerData(section, orientation, role);
}

QVariant ClipTableModel::clipIdentity(const MotionDatabase &database, int motion, int role)
{
    const DatabaseMotion &clip = database.motion(motion);
    switch (role) {
    case Qt::ToolTipRole:
        return QDir::toNativeSeparators(clip.path);
    case MotionIndexRole:
        return motion;
    case PathRole:
        return clip.path;
    case TakeRole:
        return clip.take;
    case FolderRole:
        return database.folder();
    default:
        return {};
    }
}

Qt::ItemFlags ClipTableModel::flags(const QModelIndex &index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid())
        f |= Qt::ItemIsDragEnabled | Qt::ItemNeverHasChildren;
    return f;
}

QStringList ClipTableModel::mimeTypes() const
{
    return {FrameReference::mimeType()};
}

QMimeData *ClipTableModel::mimeData(const QModelIndexList &indexes) const
{
    if (indexes.isEmpty() || !indexes.front().isValid())
        return nullptr;
    const QModelIndex &index = indexes.front();
    return FrameReference{index.data(FolderRole).toString(), index.data(PathRole).toString(),
                          index.data(TakeRole).toInt(), index.data(FrameRole).toInt()}
        .toMimeData();
}

} // namespace ms
