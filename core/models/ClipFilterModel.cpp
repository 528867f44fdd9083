#include "models/ClipFilterModel.h"

#include "models/ModelRoles.h"

namespace ms {

ClipFilterModel::ClipFilterModel(QObject *parent) : QSortFilterProxyModel(parent)
{
    setSortRole(SortRole);
    setSortCaseSensitivity(Qt::CaseInsensitive);
    setDynamicSortFilter(true);
}

void ClipFilterModel::setFilterColumns(int nameColumn, int labelColumn)
{
    m_nameColumn = nameColumn;
    m_labelColumn = labelColumn;
    invalidateRowsFilter();
}

void ClipFilterModel::setFilterText(const QString &text)
{
    const QStringList words = text.split(u' ', Qt::SkipEmptyParts);
    if (words == m_words)
        return;
    m_words = words;
    invalidateRowsFilter();
}

bool ClipFilterModel::filterAcceptsRow(int sourceRow, const QModelIndex &sourceParent) const
{
    if (m_words.isEmpty())
        return true;
    const QAbstractItemModel *source = sourceModel();
    const QString name = source->index(sourceRow, m_nameColumn, sourceParent).data().toString();
    const QString label = source->index(sourceRow, m_labelColumn, sourceParent).data().toString();
    for (const QString &word : m_words)
        if (!name.contains(word, Qt::CaseInsensitive) && !label.contains(word, Qt::CaseInsensitive))
            return false;
    return true;
}

} // namespace ms
