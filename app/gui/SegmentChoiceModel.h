#pragma once

#include <QCoreApplication>
#include <QIdentityProxyModel>

#include <memory>

namespace ms {

class MotionDatabase;
class SegmentsModel;

// The segment combo box's rows: a segment's title with how many clips match it and, in the
// list it opens (kWithBestRole), the best of them, so that every segment's results are seen
// without choosing each in turn; the closed box, in a narrow dock, keeps to what the list
// under it does not show. The clips' names are those of the database the results were found
// in.
class SegmentChoiceModel : public QIdentityProxyModel
{
    Q_DECLARE_TR_FUNCTIONS(SegmentChoiceModel)
public:
    static constexpr int kWithBestRole = Qt::UserRole + 40;

    SegmentChoiceModel(SegmentsModel *segments, QObject *parent);
    void setDatabase(std::shared_ptr<const MotionDatabase> database);

    QVariant data(const QModelIndex &index, int role) const override;

    // The texts again, in the language now chosen.
    void refreshText();

private:
    const SegmentsModel *m_segments;
    std::shared_ptr<const MotionDatabase> m_database;
};

} // namespace ms
