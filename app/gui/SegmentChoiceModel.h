#pragma once

#include <QIdentityProxyModel>

namespace ms {

class MainWindow;
class SegmentsModel;

// The segment combo box's rows: a segment's title with how many clips match it and the best of
// them, so that every segment's results are seen without choosing each in turn. The clips'
// names are those of the window's database.
class SegmentChoiceModel : public QIdentityProxyModel
{
public:
    SegmentChoiceModel(SegmentsModel *segments, MainWindow *window);

    QVariant data(const QModelIndex &index, int role) const override;

    // The texts again, in the language now chosen.
    void refreshText();

private:
    const SegmentsModel *m_segments;
    const MainWindow *m_window;
};

} // namespace ms
