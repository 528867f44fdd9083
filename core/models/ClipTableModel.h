#pragma once

#include <QAbstractTableModel>

namespace ms {

class MotionDatabase;

// What every table of database clips shares (MotionLibraryModel, SearchResultsModel): rows
// that drag as a FrameReference built from their FolderRole, PathRole, TakeRole and FrameRole
// (ModelRoles.h), column titles, the roles that say which clip a row is, and no children.
class ClipTableModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    using QAbstractTableModel::QAbstractTableModel;

    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    QStringList mimeTypes() const override;
    QMimeData *mimeData(const QModelIndexList &indexes) const override;

protected:
    // The columns' titles, in column order (set by the derived model's constructor).
    void setColumnTitles(const QStringList &titles) { m_titles = titles; }
    // The roles that identify database clip `motion` (MotionIndexRole, PathRole, TakeRole,
    // FolderRole, ToolTipRole); an invalid QVariant for any other role.
    static QVariant clipIdentity(const MotionDatabase &database, int motion, int role);

private:
    QStringList m_titles;
};

} // namespace ms
