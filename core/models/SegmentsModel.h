#pragma once

#include "search/SearchEngine.h"

#include <QAbstractListModel>

#include <vector>

namespace ms {

// The segments of the storyboard as they were last searched (the paper's combo box), each
// with its ranked results. There is always at least one row: a sketch of no segments is
// searched as one. Segments that stay keep their results when others come or go, and rows
// are inserted and removed rather than reset, so a view's current row survives.
class SegmentsModel : public QAbstractListModel
{
    Q_OBJECT
public:
    explicit SegmentsModel(QObject *parent = nullptr);

    // The keyframes of each segment (SketchSearch::segments()).
    void setSegments(const std::vector<std::vector<int>> &segments);
    void setResults(int segment, std::vector<SearchResult> results);
    void clearResults();
    const std::vector<int> &keyframes(int segment) const
    {
        return m_rows[size_t(segment)].keyframes;
    }
    const std::vector<SearchResult> &results(int segment) const
    {
        return m_rows[size_t(segment)].results;
    }

    int rowCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;

private:
    struct Row
    {
        std::vector<int> keyframes;
        std::vector<SearchResult> results;
        bool searched = false;
    };
    QString title(int row) const;
    std::vector<Row> m_rows{Row{}};
};

} // namespace ms
