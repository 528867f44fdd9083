#pragma once

#include "search/SearchEngine.h"

#include "models/ClipTableModel.h"
#include "models/MotionBeltCache.h"

#include <memory>

namespace ms {

class MotionDatabase;

// One segment's ranked search results: rank, name, label, cost and matched span, with the
// clip's Motion Belt (the span shaded) in BeltRole and a two-line SummaryRole for list views
// (ModelRoles.h). A row drags as the first frame of its matched span. The belts are built
// off the UI thread when the results are set (MotionBeltCache); a row's belt changes (its
// dataChanged) from a placeholder to the clip's key poses when it is ready.
class SearchResultsModel : public ClipTableModel
{
    Q_OBJECT
public:
    enum Column { Rank, Name, Label, Cost, Span, ColumnCount };

    explicit SearchResultsModel(QObject *parent = nullptr);
    ~SearchResultsModel() override;

    // Resets the model. The database is kept alive as long as its results are shown.
    void setResults(std::shared_ptr<const MotionDatabase> database,
                    std::vector<SearchResult> results);
    void clear();
    // The rows' text again (the frame numbering changed), keeping the rows and the selection.
    void refreshText();
    const std::vector<SearchResult> &results() const { return m_results; }
    const SearchResult &result(int row) const { return m_results[size_t(row)]; }
    const MotionDatabase *database() const { return m_database.get(); }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;

private:
    QString name(int row) const;
    QString span(int row) const;
    std::shared_ptr<const MotionDatabase> m_database;
    std::vector<SearchResult> m_results;
    MotionBeltCache m_belts;
};

} // namespace ms
