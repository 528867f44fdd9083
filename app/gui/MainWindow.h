#pragma once

#include <QMainWindow>

#include <memory>

class QComboBox;
class QLabel;
class QListWidget;

namespace ms {

class Motion;
class MotionBeltWidget;
class MotionDatabase;
class Playback;
class SkeletonView;
class SketchSearch;
class StoryboardPanel;
class TransportBar;
struct SearchResult;

// The search window of the paper: the storyboard of keyframe sketches (left), the clips that
// match it (right), and the chosen clip played on the skeleton (centre). Composition windows
// of DESIGN.md grow from here.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    // Loads the first motion of a file; a bad file is reported and the current one stays.
    bool openMotion(const QString &path);
    // Indexes the folder (new or changed files only, with a progress dialog that can cancel)
    // and searches it from then on; remembered for the next start.
    bool openDatabase(const QString &folder);
    bool openSketch(const QString &path);

    StoryboardPanel *storyboard() const { return m_storyboard; }
    QListWidget *results() const { return m_results; }
    SketchSearch *sketchSearch() const { return m_sketchSearch; }

    Playback *playback() const { return m_playback; }
    SkeletonView *view() const { return m_view; }
    MotionBeltWidget *motionBelt() const { return m_belt; }
    const Motion *motion() const { return m_motion.get(); }

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void chooseMotionFile();
    void exportMotion();
    void addRecentFile(const QString &path);
    void updateRecentMenu();
    void showAbout();
    void chooseDatabaseFolder();
    void chooseSketchFile();
    void saveSketch();
    void showResults(int segment, const std::vector<SearchResult> &results);
    void showSegment(int segment);
    void updateSegmentChoice();
    void playResult(int row);
    void showBeltOf(std::shared_ptr<const Motion> motion, const QString &path);
    void showSelectedRange(int first, int last);

    std::shared_ptr<Motion> m_motion;
    QString m_path;
    Playback *m_playback;
    SkeletonView *m_view;
    MotionBeltWidget *m_belt;
    int m_beltGeneration = 0; // a newer clip supersedes a belt still being analysed
    TransportBar *m_transport;
    QLabel *m_info;
    class QMenu *m_recentMenu = nullptr;
    StoryboardPanel *m_storyboard;
    QListWidget *m_results;
    SketchSearch *m_sketchSearch;
    std::shared_ptr<const MotionDatabase> m_database;
    QComboBox *m_segmentChoice;
    std::vector<std::vector<SearchResult>> m_segmentResults; // per segment of the sketch
    std::vector<SearchResult> m_shownResults;
};

} // namespace ms
