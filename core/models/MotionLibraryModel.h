#pragma once

#include "models/ClipTableModel.h"
#include "models/MotionBeltCache.h"

#include <memory>

namespace ms {

class MotionDatabase;

// Every clip of an open MotionDatabase, one row each in the database's order: name, label,
// duration, frames, frame rate and path, with the clip's Motion Belt in BeltRole and a
// two-line SummaryRole for list views (ModelRoles.h). Rows drag as the clip's frame
// (FrameReference); a view that knows which frame is pointed at makes its own. The belts are
// built off the UI thread when the database is set (MotionBeltCache); a row's belt changes
// (its dataChanged) from a placeholder to the clip's key poses when it is ready.
class MotionLibraryModel : public ClipTableModel
{
    Q_OBJECT
public:
    enum Column { Name, Label, Duration, Frames, Fps, Path, ColumnCount };

    explicit MotionLibraryModel(QObject *parent = nullptr);
    ~MotionLibraryModel() override;
    // The column titles and shown texts in the current language (after a language change).
    void refreshText();

    // Resets the model; nullptr empties it.
    void setDatabase(std::shared_ptr<const MotionDatabase> database);
    const MotionDatabase *database() const { return m_database.get(); }
    // The frame a row offers by default: its middle key pose, a pose that says something
    // (the first and last are often the rest pose).
    int defaultFrame(int row) const;
    // A row's whole belt now: the one built for the list when ready, else built here.
    MotionBelt belt(int row) const { return m_belts.beltNow(row); }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;

private:
    QString name(int row) const;
    std::shared_ptr<const MotionDatabase> m_database;
    MotionBeltCache m_belts;
};

} // namespace ms
