#include "models/SearchResultsModel.h"

#include "database/MotionDatabase.h"
#include "models/FrameNumbering.h"
#include "models/ModelRoles.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>

namespace ms {

SearchResultsModel::SearchResultsModel(QObject *parent) : ClipTableModel(parent)
{
    setColumnTitles({tr("Rank"), tr("Name"), tr("Label"), tr("Cost"), tr("Matched frames")});
    connect(&m_belts, &MotionBeltCache::ready, this, [this](int first, int last) {
        emit dataChanged(index(first, 0), index(last, ColumnCount - 1), {BeltRole});
    });
}

SearchResultsModel::~SearchResultsModel() = default;

void SearchResultsModel::setResults(std::shared_ptr<const MotionDatabase> database,
                                    std::vector<SearchResult> results)
{
    beginResetModel();
    m_database = std::move(database);
    m_results = m_database ? std::move(results) : std::vector<SearchResult>();
    // A result of another database (a search that finished after a change) is not shown.
    std::erase_if(m_results, [this](const SearchResult &r) {
        return r.motion < 0 || r.motion >= m_database->motionCount();
    });
    std::vector<MotionBeltCache::Entry> belts;
    belts.reserve(m_results.size());
    for (const SearchResult &r : m_results)
        belts.push_back({r.motion, r.startFrame, r.endFrame});
    m_belts.reset(m_database, std::move(belts));
    endResetModel();
}

void SearchResultsModel::clear()
{
    setResults(nullptr, {});
}

void SearchResultsModel::refreshText()
{
    if (!m_results.empty())
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1),
                         {Qt::DisplayRole, SummaryRole});
}

int SearchResultsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_results.size());
}

int SearchResultsModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString SearchResultsModel::name(int row) const
{
    return QFileInfo(m_database->motion(result(row).motion).path).completeBaseName();
}

QString SearchResultsModel::span(int row) const
{
    return tr("%1–%2")
        .arg(FrameNumbering::shown(result(row).startFrame))
        .arg(FrameNumbering::shown(result(row).endFrame));
}

QVariant SearchResultsModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid))
        return {};
    const int row = index.row();
    const SearchResult &r = result(row);
    const DatabaseMotion &clip = m_database->motion(r.motion);
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case Rank:
            return row + 1;
        case Name:
            return name(row);
        case Label:
            return clip.label;
        case Cost:
            return QLocale().toString(r.cost, 'f', 3);
        case Span:
            return span(row);
        }
        return {};
    case SortRole:
        switch (index.column()) {
        case Rank:
            return row;
        case Name:
            return name(row).toLower();
        case Label:
            return clip.label.toLower();
        case Cost:
            return r.cost;
        case Span:
            return r.startFrame;
        }
        return {};
    case SummaryRole:
        return tr("%1. %2%3\ncost %4 · frames %5")
            .arg(row + 1)
            .arg(name(row))
            .arg(clip.label.isEmpty() ? QString() : tr("  [%1]").arg(clip.label))
            .arg(QLocale().toString(r.cost, 'f', 3))
            .arg(span(row));
    case BeltRole:
        return m_database->hasPoses() ? m_belts.belt(row) : QVariant();
    case FrameRole:
        return r.startFrame;
    default:
        return clipIdentity(*m_database, r.motion, role);
    }
}

} // namespace ms
