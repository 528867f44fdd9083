#pragma once

#include "TranslatedCommand.h"
#include "search/SearchEngine.h"

#include <QObject>

#include <map>
#include <memory>

class QAction;
class QComboBox;
class QMenu;
class QModelIndex;
class QWidget;

namespace ms {

class ClipListView;
class CompositionDocks;
class MotionDatabase;
class SegmentsModel;
class SketchSearch;
class ProjectDocument;

// How the window's choices become the composed motion in the docks. Compose ▸ Generate
// composes every segment: the result the user pinned, or where none is pinned the composer's
// pick (AutoComposer). "Use This Clip for Segment N" (Enter or a double-click on a result, its
// context menu, Compose ▸ and the button under the results) pins the result and composes again
// at once. Each is one undo step of the graph's stack; selecting a result only previews it.
class CompositionController : public QObject
{
    Q_OBJECT
public:
    CompositionController(CompositionDocks *docks, ProjectDocument *document,
                          SegmentsModel *segments, QWidget *window);

    void setDatabase(std::shared_ptr<const MotionDatabase> database);
    // The sketch as searched (not owned): Generate plays each segment's keyframe poses at
    // their times, bends them towards their drawings, and tells each Warp which sketch
    // keyframes it shows, so that a keyframe drawn again is followed.
    void setSketchSearch(const SketchSearch *search) { m_sketch = search; }
    // The list of results and the combo box that says whose segment they are.
    void attachResults(ClipListView *results, QComboBox *segmentChoice);
    // "Use This Clip for Segment N" of the current result, for a menu or a button.
    QAction *useAction() const { return m_use; }

    bool generate();
    // Pins `row` of the segment's results and composes again; false when it cannot compose
    // (the reason is in the status bar; the pin stays for the next Generate when only other
    // segments' results are missing).
    bool useResult(int segment, int row);

    // Per segment, the row of the pinned result among the segment's results.
    std::map<int, int> chosenRows() const;
    // New results for the segment: its pin stays while the same clip and span is among them
    // (an opened project's choice, a segment searched again after an edit elsewhere).
    void keepChoiceAmongResults(int segment);
    void retranslate();

signals:
    // A composition is in the docks, by Generate or Use: play it from the start.
    void composed();
    // Use pinned a result for the segment, whether or not a motion could be composed with
    // it (composed: as an undo step of the composition; else kept for the next Generate, with
    // none): a project keeps the choice at once rather than at the next composition.
    void pinned(int segment, bool composed);
    void statusMessage(const QString &message);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool compose(std::map<int, SearchResult> pins, TranslatedCommand::Text undoText);
    int rowOf(int segment, const SearchResult &result) const;
    QString clipName(const SearchResult &result) const;
    void useCurrent();
    void addToMenu(QMenu *menu, const QModelIndex &index);
    void updateUseAction();

    CompositionDocks *m_docks;
    const SketchSearch *m_sketch = nullptr;
    ProjectDocument *m_document;
    SegmentsModel *m_segments;
    QWidget *m_window;
    std::shared_ptr<const MotionDatabase> m_database;
    ClipListView *m_results = nullptr;
    QComboBox *m_segmentChoice = nullptr;
    QAction *m_use;
};

} // namespace ms
