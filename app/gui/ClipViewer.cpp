#include "gui/ClipViewer.h"

#include "i18n/PhraseBreaks.h"

#include "MotionBeltWidget.h"
#include "OrbitCamera.h"
#include "SkeletonViewFactory.h"
#include "SkeletonViewport.h"
#include "analysis/MotionAnalysis.h"
#include "database/MotionDatabase.h"
#include "gui/ExportDialog.h"
#include "gui/TransportBar.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "models/FrameNumbering.h"
#include "motion/Motion.h"
#include "playback/Playback.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QVBoxLayout>

#include <algorithm>

namespace ms {

namespace {

// How the skeleton was put on the stick figure, in words: sourceName() is the token of the
// CLI's JSON.
QString humanoidText(HumanoidMap::Source source)
{
    switch (source) {
    case HumanoidMap::Source::Names:
        return ClipViewer::tr("humanoid, by its joint names");
    case HumanoidMap::Source::Topology:
        return ClipViewer::tr("humanoid, by the skeleton's shape");
    case HumanoidMap::Source::User:
        return ClipViewer::tr("humanoid, as mapped by hand");
    }
    return {};
}

} // namespace

// What the 3D view, the transport and the belt showed before a preview.
struct ClipViewer::Snapshot
{
    std::shared_ptr<Motion> motion;
    QString path, title;
    MotionBelt belt;
    QString beltId;
    FrameReference beltSource;
    int frame = 0;
    bool playing = false;
    std::optional<SketchComparison> comparison;
    OrbitCamera camera; // the user's orbit and zoom come back with the motion, not a new framing
};

ClipViewer::ClipViewer(QWidget *parent)
    : QWidget(parent), m_playback(new Playback(this)), m_view(createSkeletonView(this)),
      m_transport(new TransportBar(m_playback, this)), m_belt(new MotionBeltWidget(this)),
      m_info(new QLabel(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_transport);
    connect(m_playback, &Playback::frameChanged, m_view, &SkeletonViewport::setFrame);
    connect(m_playback, &Playback::frameChanged, m_belt, &MotionBeltWidget::setPlayhead);
    connect(m_belt, &MotionBeltWidget::frameRequested, m_playback, &Playback::setFrame);
    connect(m_belt, &MotionBeltWidget::rangeSelected, this, &ClipViewer::showSelectedRange);
    // Side by side holds the matched pose still beside its sketch.
    if (QAction *sideBySide = m_view->sideBySideAction())
        connect(sideBySide, &QAction::toggled, this, [this](bool on) {
            if (on && m_comparison) {
                m_playback->pause();
                m_playback->setFrame(m_comparison->frame);
            }
        });
}

ClipViewer::~ClipViewer() = default;

Status ClipViewer::load(const QString &path, int take)
{
    Result<std::vector<Motion>> loaded = MotionFile::load(path);
    if (!loaded)
        return Status::failure(loaded.error());
    if (take < 0 || take >= int(loaded->size()))
        return Status::failure(
            tr("%1 has no take %2").arg(QDir::toNativeSeparators(path)).arg(take + 1));
    m_path = path;
    showMotion(std::make_shared<Motion>(std::move((*loaded)[size_t(take)])),
               QFileInfo(path).fileName());
    return {};
}

bool ClipViewer::open(const QString &path, int take)
{
    const Status loaded = load(path, take);
    if (!loaded) {
        emit statusMessage(loaded.error(), 0);
        if (isVisible())
            QMessageBox::warning(this, tr("Cannot open motion"),
                                 PhraseBreaks::wrapped(loaded.error()));
    }
    return loaded.ok();
}

bool ClipViewer::openMotion(const QString &path)
{
    if (!open(path))
        return false;
    emit statusMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
    recentMotions().add(path);
    showBeltOf(m_motion, path);
    m_belt->setFrameSource({QString(), QFileInfo(path).absoluteFilePath(), 0, 0});
    return true;
}

bool ClipViewer::showClip(const MotionDatabase &database, int motion, const MotionBelt &belt,
                          int startFrame)
{
    if (motion < 0 || motion >= database.motionCount())
        return false;
    const DatabaseMotion &clip = database.motion(motion);
    if (!open(database.folder() + u'/' + clip.path, clip.take))
        return false;
    setBelt(belt, u"db:"_qs + database.folder() + u'/' + clip.path,
            {database.folder(), clip.path, clip.take, 0});
    m_playback->setFrame(startFrame);
    m_playback->play();
    emit statusMessage(
        tr("%1%2: drag a key pose from its Motion Belt into the storyboard to search for it")
            .arg(QFileInfo(clip.path).completeBaseName())
            .arg(clip.label.isEmpty() ? QString() : tr(" [%1]").arg(clip.label)),
        8000);
    return true;
}

void ClipViewer::addPlaybackActions(QMenu *menu)
{
    menu->addAction(tr("&Play / Pause"), QKeySequence(Qt::Key_Space), m_playback,
                    &Playback::togglePlaying);
    menu->addAction(tr("&Next Frame"), QKeySequence(Qt::Key_Period), m_playback,
                    &Playback::stepForward);
    menu->addAction(tr("P&revious Frame"), QKeySequence(Qt::Key_Comma), m_playback,
                    &Playback::stepBackward);
    menu->addAction(tr("Next &Key Pose"), QKeySequence(Qt::Key_BracketRight), this,
                    [this] { stepKeyPose(+1); });
    menu->addAction(tr("Previous K&ey Pose"), QKeySequence(Qt::Key_BracketLeft), this,
                    [this] { stepKeyPose(-1); });
    menu->addAction(tr("&Frame All"), QKeySequence(Qt::Key_F), m_view,
                    &SkeletonViewport::frameMotion);
}

void ClipViewer::addFileActions(QMenu *file)
{
    file->addAction(tr("&Import Motion…"), QKeySequence::Open, this, &ClipViewer::chooseMotionFile);
    QMenu *recent = file->addMenu(tr("Recent &Motions"));
    connect(recent, &QMenu::aboutToShow, this, [this, recent] {
        fillRecentMenu(
            recent, recentMotions(),
            {tr("%1 (missing)"), tr("This file cannot be found"), tr("Motion missing"),
             tr("%1 is no longer there; it is removed from the recent motions."),
             tr("Remove Missing Files"), tr("Clear Menu")},
            [this](const QString &path) { openMotion(path); }, this);
    });
    recent->setEnabled(!recentMotions().list().isEmpty());
    file->addAction(tr("&Export Motion…"), QKeySequence(tr("Ctrl+E")), this,
                    &ClipViewer::exportMotion);
}

void ClipViewer::chooseMotionFile()
{
    QSettings settings;
    QStringList patterns;
    for (const QString &suffix : MotionFile::importSuffixes())
        patterns << QStringLiteral("*.") + suffix;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import Motion"), settings.value(QStringLiteral("files/lastFolder")).toString(),
        tr("Motion files (%1);;All files (*)").arg(patterns.join(u' ')));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/lastFolder"), QFileInfo(path).absolutePath());
    openMotion(path);
}

QString ClipViewer::suggestedExportPath() const
{
    // Never into the motion library the clip came from (anywhere in it, not only beside the
    // clip), nor beside a file opened on its own.
    const QFileInfo shown(m_path);
    const QString library = m_belt->frameSource().database;
    return ExportDialog::suggestedPath(library.isEmpty() ? shown.absolutePath() : library,
                                       shown.completeBaseName() + QStringLiteral("_export.fbx"));
}

void ClipViewer::exportMotion()
{
    if (!m_motion) {
        emit statusMessage(tr("Nothing to export: choose a clip or import a motion first"), 5000);
        return;
    }
    const QString suggested = suggestedExportPath();
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Motion"), suggested, tr("FBX (*.fbx);;BVH (*.bvh);;glTF binary (*.glb)"));
    if (path.isEmpty())
        return;
    if (const Status saved = MotionFile::save(*m_motion, path); !saved) {
        QMessageBox::warning(this, tr("Export failed"), PhraseBreaks::wrapped(saved.error()));
    } else {
        ExportDialog::rememberPlace(path);
        emit statusMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
    }
}

void ClipViewer::showMotion(std::shared_ptr<Motion> motion, const QString &title)
{
    if (!m_previewShowing)
        m_beforePreview.reset(); // what the preview replaced is replaced for good
    m_comparison.reset();        // as the view's: it belonged to the motion shown before
    m_motion = std::move(motion);
    m_view->setMotion(m_motion);
    m_playback->setClip(m_motion->frameCount(), m_motion->fps());
    updateInfo();
    if (!title.isEmpty())
        emit titleChanged(tr("%1 — MotionSketch").arg(title));
}

void ClipViewer::showBeltOf(std::shared_ptr<const Motion> motion, const QString &id)
{
    m_belt->clear();
    m_beltAnalysis.run(
        [motion = std::move(motion)](const std::atomic<bool> &) {
            const Result<MotionSummary> summary = analyzeMotion(*motion);
            return summary ? MotionBelt::fromSummary(*summary) : MotionBelt();
        },
        [this, id](const MotionBelt &belt) {
            m_belt->setBelt(belt, id);
            m_belt->setPlayhead(m_playback->frame());
        });
}

void ClipViewer::setBelt(const MotionBelt &belt, const QString &id, const FrameReference &source)
{
    m_beltAnalysis.cancel();
    m_belt->setBelt(belt, id);
    m_belt->setFrameSource(source);
}

void ClipViewer::stepKeyPose(int direction)
{
    const std::vector<int> &frames = m_belt->belt().frames;
    const int now = m_playback->frame();
    if (direction > 0) {
        const auto next = std::upper_bound(frames.begin(), frames.end(), now);
        if (next != frames.end())
            m_playback->setFrame(*next);
    } else {
        const auto next = std::lower_bound(frames.begin(), frames.end(), now);
        if (next != frames.begin())
            m_playback->setFrame(*(next - 1));
    }
}

void ClipViewer::setComparison(std::optional<SketchComparison> comparison)
{
    m_comparison = std::move(comparison);
    m_view->setComparison(m_comparison);
}

void ClipViewer::preview(const QString &titleNow, const std::function<void()> &show)
{
    if (!m_beforePreview)
        m_beforePreview = std::make_unique<Snapshot>(Snapshot{
            m_motion, m_path, titleNow, m_belt->belt(), m_belt->clipId(), m_belt->frameSource(),
            m_playback->frame(), m_playback->isPlaying(), m_comparison, m_view->camera()});
    m_previewShowing = true;
    show();
    m_previewShowing = false;
}

std::optional<QString> ClipViewer::endPreview()
{
    if (!m_beforePreview)
        return std::nullopt;
    const std::unique_ptr<Snapshot> shown = std::move(m_beforePreview);
    m_previewShowing = true;
    if (shown->motion) {
        showMotion(shown->motion, QString());
    } else {
        m_motion.reset();
        m_view->setMotion(nullptr);
        m_playback->setClip(0, m_playback->fps());
    }
    m_view->setCamera(shown->camera);
    m_previewShowing = false;
    m_path = shown->path;
    m_beltAnalysis.cancel(); // a belt still being made for the preview is not wanted
    if (shown->belt.frameCount > 0)
        m_belt->setBelt(shown->belt, shown->beltId);
    else
        m_belt->clear();
    m_belt->setFrameSource(shown->beltSource);
    m_playback->setFrame(shown->frame);
    shown->playing ? m_playback->play() : m_playback->pause();
    setComparison(shown->comparison);
    return shown->title;
}

// The status bar's line about the motion shown.
void ClipViewer::updateInfo()
{
    if (!m_motion)
        return;
    const Result<HumanoidMap> map = HumanoidMap::detect(*m_motion);
    m_info->setText(tr("%L1 joints · %L2 frames · %L3 fps · %4")
                        .arg(m_motion->jointCount())
                        .arg(m_motion->frameCount())
                        .arg(m_motion->fps())
                        .arg(map ? humanoidText(map->source()) : map.error()));
}

void ClipViewer::refreshText()
{
    updateInfo();
    m_transport->refresh();
    m_view->update();
    m_belt->update();
}

void ClipViewer::showSelectedRange(int first, int last)
{
    if (first < 0) {
        emit statusMessage(QString(), 0);
        return;
    }
    const double fps = m_playback->fps();
    emit statusMessage(tr("Frames %1–%2 selected (%L3 frames, %L4 s)")
                           .arg(FrameNumbering::shown(first))
                           .arg(FrameNumbering::shown(last))
                           .arg(last - first + 1)
                           .arg((last - first + 1) / fps, 0, 'f', 2),
                       0);
}

} // namespace ms
