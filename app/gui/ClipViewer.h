#pragma once

#include "LatestOnly.h"
#include "Result.h"
#include "SketchComparison.h"
#include "gui/RecentList.h"
#include "models/FrameReference.h"
#include "models/MotionBelt.h"

#include <QWidget>

#include <functional>
#include <memory>
#include <optional>

class QLabel;
class QMenu;

namespace ms {

class Motion;
class MotionDatabase;
class MotionBeltWidget;
class Playback;
class SkeletonViewport;
class TransportBar;

// The clip on screen: the 3D view over the transport (the window's centre), the clip's Motion
// Belt (docked by the window under them) and a line about the skeleton (for the status bar),
// all driven by one Playback. The window decides what to show; the viewer shows it, keeps the
// belt in step and brings back what a passing preview replaced.
class ClipViewer : public QWidget
{
    Q_OBJECT
public:
    explicit ClipViewer(QWidget *parent = nullptr);
    ~ClipViewer() override;

    Playback *playback() const { return m_playback; }
    SkeletonViewport *view() const { return m_view; }
    TransportBar *transport() const { return m_transport; }
    MotionBeltWidget *belt() const { return m_belt; }
    QLabel *skeletonInfo() const { return m_info; }

    const std::shared_ptr<Motion> &motion() const { return m_motion; }
    // The file the motion came from (or where a composed one would be written): what Export
    // Motion suggests.
    const QString &path() const { return m_path; }
    // Where File ▸ Export Motion suggests writing the motion shown.
    QString suggestedExportPath() const;
    void setPath(const QString &path) { m_path = path; }

    // Take `take` of a motion file, shown as showMotion() does; the reason when it cannot be.
    Status load(const QString &path, int take = 0);
    // load(), saying why not in the status bar (and a message box while the window shows).
    bool open(const QString &path, int take = 0);
    // A motion file of the user's (File ▸ Import Motion, Recent Motions): its first take with
    // its belt, remembered among the recent motions.
    bool openMotion(const QString &path);
    // Database clip `motion` with the belt its key poses make, played from startFrame.
    bool showClip(const MotionDatabase &database, int motion, const MotionBelt &belt,
                  int startFrame);
    // File ▸ Import Motion…, Recent Motions and Export Motion…, at the menu's end.
    void addFileActions(QMenu *file);
    // The Playback menu's entries: play, step a frame or a key pose, frame the figure.
    void addPlaybackActions(QMenu *menu);
    static RecentList recentMotions() { return {QStringLiteral("files/recent"), 10}; }
    // The motion in the 3D view and the transport (not the belt), the window titled by title.
    void showMotion(std::shared_ptr<Motion> motion, const QString &title);
    // The belt of the motion shown, made on a worker thread; shown unless another belt has
    // been asked for meanwhile. id names the clip for the belt's thumbnails.
    void showBeltOf(std::shared_ptr<const Motion> motion, const QString &id);
    // A belt made already (the database's key poses).
    void setBelt(const MotionBelt &belt, const QString &id, const FrameReference &source);
    // The frame of the next (+1) or previous (-1) key pose of the belt.
    void stepKeyPose(int direction);

    // The shown result's keyframe sketch and matched frame (View ▸ Side by Side with Sketch).
    const std::optional<SketchComparison> &comparison() const { return m_comparison; }
    void setComparison(std::optional<SketchComparison> comparison);

    // A passing preview (the database browser's hover): show() shows it, and what was on
    // screen before, with the window's title then, is kept for endPreview(), which shows it
    // again (motion, belt, camera, frame, playing or not) unless something else was shown
    // since. Previews in a row keep the first one's.
    void preview(const QString &titleNow, const std::function<void()> &show);
    // The title to put back; none when there was nothing to bring back.
    std::optional<QString> endPreview();
    bool isPreviewing() const { return m_beforePreview != nullptr; }

    // Texts and frame numbers drawn again (language or frame numbering changed).
    void refreshText();

signals:
    void titleChanged(const QString &title);
    void statusMessage(const QString &message, int timeout);

private:
    void updateInfo();
    struct Snapshot;
    void showSelectedRange(int first, int last);
    void chooseMotionFile();
    void exportMotion();

    Playback *m_playback;
    SkeletonViewport *m_view;
    TransportBar *m_transport;
    MotionBeltWidget *m_belt;
    QLabel *m_info;
    std::shared_ptr<Motion> m_motion;
    QString m_path;
    std::optional<SketchComparison> m_comparison;
    std::unique_ptr<Snapshot> m_beforePreview;
    bool m_previewShowing = false;               // preview()'s show is running
    LatestOnly<MotionBelt> m_beltAnalysis{this}; // a newer belt supersedes one being made
};

} // namespace ms
