#pragma once

#include <QMainWindow>

#include <memory>

class QLabel;

namespace ms {

class Motion;
class Playback;
class SkeletonView;
class TransportBar;

// For now: open a motion file and play it. The sketch storyboard, search and composition
// windows of DESIGN.md grow from here.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    // Loads the first motion of a file; a bad file is reported and the current one stays.
    bool openMotion(const QString &path);

    Playback *playback() const { return m_playback; }
    SkeletonView *view() const { return m_view; }
    const Motion *motion() const { return m_motion.get(); }

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void chooseMotionFile();
    void exportMotion();
    void addRecentFile(const QString &path);
    void updateRecentMenu();
    void showAbout();

    std::shared_ptr<Motion> m_motion;
    QString m_path;
    Playback *m_playback;
    SkeletonView *m_view;
    TransportBar *m_transport;
    QLabel *m_info;
    class QMenu *m_recentMenu = nullptr;
};

} // namespace ms
