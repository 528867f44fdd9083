#include "gui/CompositionController.h"

#include "i18n/PhraseBreaks.h"

#include "ClipListView.h"
#include "database/MotionDatabase.h"
#include "graph/AutoComposer.h"
#include "gui/CompositionDocks.h"
#include "gui/SketchSearch.h"
#include "models/SegmentsModel.h"
#include "project/ProjectDocument.h"
#include "project/Storyboard.h"
#include "sketch/SketchFile.h"

#include <QAction>
#include <QComboBox>
#include <QFileInfo>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QMenu>
#include <QMessageBox>
#include <QPointer>

namespace ms {

CompositionController::CompositionController(CompositionDocks *docks, ProjectDocument *document,
                                             SegmentsModel *segments, QWidget *window)
    : QObject(window), m_docks(docks), m_document(document), m_segments(segments), m_window(window),
      m_use(new QAction(this))
{
    docks->setSketchSource([board = QPointer<Storyboard>(document->storyboard())] {
        return board ? SketchFile::toJson(board->sketch()) : QByteArray();
    });
    // Drawn or opened, a sketch other than the graph's makes the graph stale.
    connect(document->storyboard(), &Storyboard::changed, docks, &CompositionDocks::checkSketch);
    connect(document->storyboard(), &Storyboard::wasReset, docks, &CompositionDocks::checkSketch);
    connect(docks, &CompositionDocks::regenerateRequested, this, &CompositionController::generate);
    connect(m_use, &QAction::triggered, this, &CompositionController::useCurrent);
    retranslate();
}

void CompositionController::setDatabase(std::shared_ptr<const MotionDatabase> database)
{
    m_database = std::move(database);
    m_docks->setDatabaseFolder(m_database ? m_database->folder() : QString());
    m_document->clearPins();
    updateUseAction();
}

void CompositionController::attachResults(ClipListView *results, QComboBox *segmentChoice)
{
    m_results = results;
    m_segmentChoice = segmentChoice;
    results->installEventFilter(this); // Enter
    connect(results, &ClipListView::doubleClicked, this, [this](const QModelIndex &index) {
        if (index.isValid())
            useResult(m_segmentChoice->currentIndex(), index.row());
    });
    connect(results, &ClipListView::contextMenuAboutToShow, this,
            &CompositionController::addToMenu);
    connect(results->selectionModel(), &QItemSelectionModel::currentChanged, this,
            &CompositionController::updateUseAction);
    connect(results->model(), &QAbstractItemModel::modelReset, this,
            &CompositionController::updateUseAction);
    connect(segmentChoice, &QComboBox::currentIndexChanged, this,
            &CompositionController::updateUseAction);
    updateUseAction();
}

void CompositionController::retranslate()
{
    m_use->setToolTip(tr("Makes the chosen result its segment's clip and composes the motion "
                         "again (Enter or a double-click in the list)"));
    updateUseAction();
}

void CompositionController::updateUseAction()
{
    const int segment = m_segmentChoice ? m_segmentChoice->currentIndex() : -1;
    m_use->setText(segment >= 0 ? tr("&Use This Clip for Segment %1").arg(segment + 1)
                                : tr("&Use This Clip for Its Segment"));
    m_use->setEnabled(segment >= 0 && m_results && m_results->currentIndex().isValid());
}

bool CompositionController::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_results && event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent *>(event)->key();
        if (key == Qt::Key_Return || key == Qt::Key_Enter) {
            useCurrent();
            return true;
        }
    }
    return QObject::eventFilter(watched, event);
}

void CompositionController::useCurrent()
{
    if (m_results && m_segmentChoice && m_results->currentIndex().isValid())
        useResult(m_segmentChoice->currentIndex(), m_results->currentIndex().row());
}

void CompositionController::addToMenu(QMenu *menu, const QModelIndex &index)
{
    const int segment = m_segmentChoice ? m_segmentChoice->currentIndex() : -1;
    if (!index.isValid() || segment < 0)
        return;
    auto *use = new QAction(tr("Use This &Clip for Segment %1").arg(segment + 1), menu);
    connect(use, &QAction::triggered, this,
            [this, segment, row = index.row()] { useResult(segment, row); });
    QAction *first = menu->actions().value(0);
    menu->insertAction(first, use);
    menu->insertSeparator(first);
}

int CompositionController::rowOf(int segment, const SearchResult &result) const
{
    if (segment < 0 || segment >= m_segments->rowCount())
        return -1;
    return indexOfSpan(m_segments->results(segment), result);
}

QString CompositionController::clipName(const SearchResult &result) const
{
    if (!m_database || result.motion < 0 || result.motion >= m_database->motionCount())
        return {};
    return QFileInfo(m_database->motion(result.motion).path).completeBaseName();
}

std::map<int, int> CompositionController::chosenRows() const
{
    std::map<int, int> rows;
    for (const auto &[segment, result] : m_document->pins())
        if (const int row = rowOf(segment, result); row >= 0)
            rows[segment] = row;
    return rows;
}

void CompositionController::keepChoiceAmongResults(int segment)
{
    const auto pin = m_document->pins().find(segment);
    if (pin != m_document->pins().end() && rowOf(segment, pin->second) < 0)
        m_document->clearPin(segment);
}

bool CompositionController::generate()
{
    if (!compose(m_document->pins(), [] { return tr("Generate motion"); }))
        return false;
    const Composition *composition = m_docks->composition();
    QStringList parts;
    for (const SegmentChoice &c : composition->segments)
        parts << QFileInfo(c.path).completeBaseName();
    QString message = tr("Composed %1 (%n frames); Edit ▸ Undo brings back the graph before", "",
                         composition->motion->motion.frameCount())
                          .arg(parts.join(u" → "_qs));
    // What the composition could not do as sketched (a keyframe played late) is said at once.
    const QStringList &notes = composition->motion->notes;
    if (!notes.isEmpty())
        message =
            tr("%1. %n note(s): %2", "", int(notes.size())).arg(message, notes.join(u"; "_qs));
    emit statusMessage(message);
    return true;
}

bool CompositionController::useResult(int segment, int row)
{
    if (segment < 0 || segment >= m_segments->rowCount() || row < 0 ||
        row >= int(m_segments->results(segment).size())) {
        emit statusMessage(tr("Segment %1 has no matching clips yet: draw its keyframes, or "
                              "wait for its search")
                               .arg(segment + 1));
        return false;
    }
    const SearchResult result = m_segments->results(segment)[size_t(row)];
    const QString name = clipName(result);
    for (int s = 0; s < m_segments->rowCount(); ++s)
        if (m_segments->results(s).empty()) {
            m_document->setPin(segment, result); // for the Generate once they are there
            emit pinned(segment, false);
            emit statusMessage(tr("Segment %1 will use %2; segment %3 has no matching clip yet, "
                                  "so there is no motion to compose: draw it, or wait for its "
                                  "search")
                                   .arg(segment + 1)
                                   .arg(name)
                                   .arg(s + 1));
            return false;
        }
    std::map<int, SearchResult> pins = m_document->pins();
    pins[segment] = result;
    if (!compose(std::move(pins), [name, segment] {
            return tr("Use %1 for segment %2").arg(name).arg(segment + 1);
        }))
        return false;
    emit pinned(segment, true);
    emit statusMessage(tr("Segment %1 now uses %2 (result %3) and the motion is composed "
                          "again; Edit ▸ Undo brings back the graph before")
                           .arg(segment + 1)
                           .arg(name)
                           .arg(row + 1));
    return true;
}

// Every segment: its pinned result, or the composer's pick among its best.
bool CompositionController::compose(std::map<int, SearchResult> pins,
                                    TranslatedCommand::Text undoText)
{
    const int count = m_segments->rowCount();
    if (!m_database || count == 0) {
        emit statusMessage(tr("Nothing to compose: open a database and draw a sketch"));
        return false;
    }
    std::erase_if(pins, [count](const auto &pin) { return pin.first >= count; });
    std::vector<std::vector<SearchResult>> candidates;
    for (int s = 0; s < count; ++s) {
        std::vector<SearchResult> results = m_segments->results(s);
        if (results.empty()) {
            emit statusMessage(
                tr("Segment %1 has no matching clip yet: draw it, or wait for its search")
                    .arg(s + 1));
            return false;
        }
        if (const auto pin = pins.find(s); pin != pins.end())
            results = {pin->second};
        candidates.push_back(std::move(results));
    }
    AutoComposeOptions options;
    options.character = m_docks->character();
    if (m_sketch && m_sketch->keyTimes().size() == candidates.size())
        options.keyTimes = m_sketch->keyTimes();
    if (m_sketch && m_sketch->drawings().size() == candidates.size())
        options.drawings = m_sketch->drawings();
    if (m_sketch && m_sketch->readKeyframes().size() == candidates.size())
        options.sketchKeyframes = m_sketch->readKeyframes();
    // The route as it is now on the floor plan (it needs no reading).
    options.route = m_document->storyboard()->sketch().path;
    Result<Composition> made =
        AutoComposer::compose(*m_database, candidates, m_docks->clipLoader(), options);
    if (!made) {
        emit statusMessage(made.error());
        if (m_window->isVisible())
            QMessageBox::warning(m_window, tr("Cannot compose"),
                                 PhraseBreaks::wrapped(made.error()));
        return false;
    }
    // A pinned segment had one candidate: its place is its rank among the segment's results.
    for (const auto &[segment, pin] : pins)
        if (const int row = rowOf(segment, pin); row >= 0)
            made->segments[size_t(segment)].candidate = row;
    m_docks->compose(std::make_shared<const Composition>(std::move(*made)), std::move(pins),
                     undoText);
    emit composed();
    return true;
}

} // namespace ms
