#include "gui/ResultsPanel.h"

#include "ClipListView.h"
#include "gui/SegmentChoiceModel.h"
#include "models/ModelRoles.h"
#include "models/SearchResultsModel.h"
#include "models/SegmentsModel.h"

#include <QAbstractItemView>
#include <QComboBox>
#include <QSignalBlocker>
#include <QStyledItemDelegate>
#include <QToolButton>
#include <QVBoxLayout>

namespace ms {

namespace {

// The combo box's list shows each segment with its best clip, the closed box without.
class WithBestClipDelegate : public QStyledItemDelegate
{
public:
    using QStyledItemDelegate::QStyledItemDelegate;

protected:
    void initStyleOption(QStyleOptionViewItem *option, const QModelIndex &index) const override
    {
        QStyledItemDelegate::initStyleOption(option, index);
        option->text = index.data(SegmentChoiceModel::kWithBestRole).toString();
    }
};

} // namespace

ResultsPanel::ResultsPanel(SegmentsModel *segments, QWidget *parent)
    : QWidget(parent), m_segments(segments),
      m_segmentTitles(new SegmentChoiceModel(segments, this)), m_segmentChoice(new QComboBox(this)),
      m_list(new ClipListView(this)), m_model(new SearchResultsModel(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    m_segmentChoice->setModel(m_segmentTitles);
    m_segmentChoice->setItemDelegate(new WithBestClipDelegate(m_segmentChoice));
    // The list's width sets the dock's, not the longest title.
    m_segmentChoice->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_segmentChoice->setMinimumContentsLength(16);
    // ...but as wide as the panel, so that the title shows whole where there is room.
    m_segmentChoice->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    layout->addWidget(m_segmentChoice);
    layout->addWidget(m_list, 1);
    m_list->setModel(m_model);
    // Room for a Bandai Namco name ("dataset-2_walk-turn-left_active_010") on a row's first line;
    // a longer one is elided there and whole in the row's tooltip.
    m_list->setMinimumWidth(300);
    connect(m_segmentChoice, &QComboBox::currentIndexChanged, this, &ResultsPanel::showSegment);
    // A title elided in a narrow dock is whole in its tooltip, with its best clip.
    auto wholeTitle = [this] {
        m_segmentChoice->setToolTip(
            m_segmentChoice->currentData(SegmentChoiceModel::kWithBestRole).toString());
    };
    connect(m_segmentChoice, &QComboBox::currentIndexChanged, this, wholeTitle);
    connect(m_segmentTitles, &QAbstractItemModel::dataChanged, this, wholeTitle);
    retranslateUi();
}

int ResultsPanel::currentSegment() const
{
    return m_segmentChoice->currentIndex();
}

void ResultsPanel::setUseAction(QAction *use)
{
    auto *button = new QToolButton(this);
    button->setDefaultAction(use);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    layout()->addWidget(button);
}

void ResultsPanel::setDatabase(std::shared_ptr<const MotionDatabase> database)
{
    m_database = std::move(database);
    m_segmentTitles->setDatabase(m_database);
    m_model->clear();
}

void ResultsPanel::retranslateUi()
{
    m_segmentChoice->setToolTip(tr("Each segment of the storyboard has its own matching clips"));
    m_list->setToolTip(tr("Clips matching the segment, best first; choose one to play its "
                          "matched part, drag a key pose into the storyboard"));
    m_model->refreshText(); // the summaries in the result list
    m_segmentTitles->refreshText();
}

void ResultsPanel::updateSegments()
{
    m_segmentChoice->setEnabled(m_segments->rowCount() > 1);
    fitPopup();
    showSegment(m_segmentChoice->currentIndex());
    if (m_keyframe >= 0)
        showSegmentOfKeyframe(m_keyframe);
}

bool ResultsPanel::setResults(int segment, const std::vector<SearchResult> &results, bool playFirst)
{
    m_segments->setResults(segment, results);
    fitPopup();
    if (segment != m_segmentChoice->currentIndex())
        return false;
    showSegment(segment);
    if (!playFirst || results.empty())
        return false;
    m_list->setCurrentIndex(m_model->index(0, 0)); // which plays it
    return true;
}

void ResultsPanel::showSegmentOfKeyframe(int keyframe)
{
    m_keyframe = keyframe;
    for (int segment = 0; segment < m_segments->rowCount(); ++segment)
        if (m_segments->index(segment).data(KeyframesRole).toList().contains(keyframe)) {
            m_segmentChoice->setCurrentIndex(segment);
            return;
        }
}

void ResultsPanel::showSegment(int segment)
{
    if (segment < 0 || segment >= m_segments->rowCount())
        return;
    const QSignalBlocker blocker(m_list->selectionModel());
    m_model->setResults(m_database, m_segments->results(segment));
    // Another segment's list starts at its best; new results of the same keep the place.
    if (std::exchange(m_shown, segment) != segment)
        m_list->scrollToTop();
}

// The combo box's popup shows whole titles (the best clips' names) however narrow the box.
void ResultsPanel::fitPopup()
{
    m_segmentChoice->view()->setMinimumWidth(m_segmentChoice->view()->sizeHintForColumn(0) + 16);
}

} // namespace ms
