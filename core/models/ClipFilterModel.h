#pragma once

#include <QSortFilterProxyModel>

namespace ms {

// Filtering and sorting of a clip model (MotionLibraryModel, SearchResultsModel): a row stays
// when every word of the filter text is found in its name or its label (case-insensitive, so
// "punch fast" finds dataset-1_punch_fast_001); columns sort by their SortRole, so durations
// and costs sort as numbers.
class ClipFilterModel : public QSortFilterProxyModel
{
    Q_OBJECT
public:
    explicit ClipFilterModel(QObject *parent = nullptr);

    // The columns of the source model searched by the filter text.
    void setFilterColumns(int nameColumn, int labelColumn);
    QString filterText() const { return m_words.join(u' '); }
    void setFilterText(const QString &text);

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex &sourceParent) const override;

private:
    QStringList m_words;
    int m_nameColumn = 0;
    int m_labelColumn = 1;
};

} // namespace ms
