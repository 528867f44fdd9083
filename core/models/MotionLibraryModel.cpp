#include "models/MotionLibraryModel.h"

#include "database/MotionDatabase.h"
#include "models/ModelRoles.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>

namespace ms {

MotionLibraryModel::MotionLibraryModel(QObject *parent) : ClipTableModel(parent)
{
    refreshText();
    connect(&m_belts, &MotionBeltCache::ready, this, [this](int first, int last) {
        emit dataChanged(index(first, 0), index(last, ColumnCount - 1), {BeltRole});
    });
}

MotionLibraryModel::~MotionLibraryModel() = default;

void MotionLibraryModel::refreshText()
{
    setColumnTitles({tr("Name"), tr("Label"), tr("Duration"), tr("Frames"), tr("FPS"), tr("Path")});
    emit headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
    if (rowCount() > 0) // the durations' unit, the tool tips
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

void MotionLibraryModel::setDatabase(std::shared_ptr<const MotionDatabase> database)
{
    beginResetModel();
    m_database = std::move(database);
    std::vector<MotionBeltCache::Entry> belts(size_t(m_database ? m_database->motionCount() : 0));
    for (size_t i = 0; i < belts.size(); ++i)
        belts[i].motion = int(i);
    m_belts.reset(m_database, std::move(belts));
    endResetModel();
}

int MotionLibraryModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() || !m_database ? 0 : m_database->motionCount();
}

int MotionLibraryModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

int MotionLibraryModel::defaultFrame(int row) const
{
    if (!m_database || row < 0 || row >= m_database->motionCount())
        return 0;
    const std::vector<int> &keyframes = m_database->motion(row).keyframes;
    return keyframes.empty() ? 0 : keyframes[keyframes.size() / 2];
}

QString MotionLibraryModel::name(int row) const
{
    const DatabaseMotion &clip = m_database->motion(row);
    const QString base = QFileInfo(clip.path).completeBaseName();
    return clip.take > 0 ? tr("%1 (take %2)").arg(base).arg(clip.take + 1) : base;
}

QVariant MotionLibraryModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid) || !m_database)
        return {};
    const int row = index.row();
    const DatabaseMotion &clip = m_database->motion(row);
    const double seconds = clip.fps > 0 ? clip.frames / clip.fps : 0.0;
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case Name:
            return name(row);
        case Label:
            return clip.label;
        case Duration:
            return tr("%1 s").arg(QLocale().toString(seconds, 'f', 2));
        case Frames:
            return clip.frames;
        case Fps:
            return QLocale().toString(clip.fps, 'g', 4);
        case Path:
            return QDir::toNativeSeparators(clip.path);
        }
        return {};
    case SortRole:
        switch (index.column()) {
        case Name:
            return name(row).toLower();
        case Label:
            return clip.label.toLower();
        case Duration:
            return seconds;
        case Frames:
            return clip.frames;
        case Fps:
            return clip.fps;
        case Path:
            return clip.path.toLower();
        }
        return {};
    case Qt::TextAlignmentRole:
        return index.column() == Duration || index.column() == Frames || index.column() == Fps
                   ? QVariant(Qt::AlignRight | Qt::AlignVCenter)
                   : QVariant();
    case SummaryRole:
        return tr("%1%2\n%3 s · %4 frames · %5 fps")
            .arg(name(row))
            .arg(clip.label.isEmpty() ? QString() : tr("  [%1]").arg(clip.label))
            .arg(QLocale().toString(seconds, 'f', 2))
            .arg(clip.frames)
            .arg(QLocale().toString(clip.fps, 'g', 4));
    case BeltRole:
        return m_database->hasPoses() ? m_belts.belt(row) : QVariant();
    case FrameRole:
        return defaultFrame(row);
    default:
        return clipIdentity(*m_database, row, role);
    }
}

} // namespace ms
