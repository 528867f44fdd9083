#include "gui/MainWindow.h"

#include "SkeletonView.h"
#include "gui/TransportBar.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "motion/Motion.h"
#include "playback/Playback.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>

namespace ms {

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent), m_playback(new Playback(this))
{
    setWindowTitle(tr("MotionSketch"));
    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_view = new SkeletonView(central);
    m_transport = new TransportBar(m_playback, central);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_transport);
    setCentralWidget(central);
    m_info = new QLabel(this);
    statusBar()->addPermanentWidget(m_info);
    connect(m_playback, &Playback::frameChanged, m_view, &SkeletonView::setFrame);

    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *open = file->addAction(tr("&Open Motion…"), this, &MainWindow::chooseMotionFile);
    open->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    QAction *exportAction = file->addAction(tr("&Export Motion…"), this, &MainWindow::exportMotion);
    exportAction->setShortcut(QKeySequence(tr("Ctrl+E")));
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu *playMenu = menuBar()->addMenu(tr("&Playback"));
    QAction *play = playMenu->addAction(tr("&Play / Pause"), m_playback, &Playback::togglePlaying);
    play->setShortcut(Qt::Key_Space);
    playMenu->addAction(tr("&Next Frame"), QKeySequence(Qt::Key_Period), m_playback,
                        &Playback::stepForward);
    playMenu->addAction(tr("P&revious Frame"), QKeySequence(Qt::Key_Comma), m_playback,
                        &Playback::stepBackward);
    playMenu->addAction(tr("&Frame All"), QKeySequence(Qt::Key_F), m_view,
                        &SkeletonView::frameMotion);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About MotionSketch"), this, &MainWindow::showAbout);

    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    updateRecentMenu();
    statusBar()->showMessage(tr("Open a BVH, FBX, glTF, Collada or ASF/AMC file (Ctrl+O)"));
}

MainWindow::~MainWindow() = default;

bool MainWindow::openMotion(const QString &path)
{
    Result<Motion> loaded = MotionFile::loadFirst(path);
    if (!loaded) {
        statusBar()->showMessage(loaded.error());
        if (isVisible())
            QMessageBox::warning(this, tr("Cannot open motion"), loaded.error());
        return false;
    }
    m_motion = std::make_shared<Motion>(std::move(*loaded));
    m_path = path;
    m_view->setMotion(m_motion);
    m_playback->setClip(m_motion->frameCount(), m_motion->fps());
    const Result<HumanoidMap> map = HumanoidMap::detect(*m_motion);
    m_info->setText(tr("%1 joints · %2 frames · %3 fps · %4")
                        .arg(m_motion->jointCount())
                        .arg(m_motion->frameCount())
                        .arg(m_motion->fps())
                        .arg(map ? tr("humanoid (%1)").arg(map->sourceName()) : map.error()));
    setWindowTitle(tr("%1 — MotionSketch").arg(QFileInfo(path).fileName()));
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
    addRecentFile(path);
    return true;
}

void MainWindow::chooseMotionFile()
{
    QSettings settings;
    QStringList patterns;
    for (const QString &suffix : MotionFile::importSuffixes())
        patterns << QStringLiteral("*.") + suffix;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open Motion"), settings.value(QStringLiteral("files/lastFolder")).toString(),
        tr("Motion files (%1);;All files (*)").arg(patterns.join(u' ')));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/lastFolder"), QFileInfo(path).absolutePath());
    openMotion(path);
}

void MainWindow::exportMotion()
{
    if (!m_motion)
        return;
    const QString suggested = QFileInfo(m_path).absolutePath() + u'/' +
                              QFileInfo(m_path).completeBaseName() + QStringLiteral("_export.fbx");
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Motion"), suggested, tr("FBX (*.fbx);;BVH (*.bvh);;glTF binary (*.glb)"));
    if (path.isEmpty())
        return;
    const Status status = MotionFile::save(*m_motion, path);
    if (!status)
        QMessageBox::warning(this, tr("Export failed"), status.error());
    else
        statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
}

void MainWindow::addRecentFile(const QString &path)
{
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("files/recent")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > 10)
        recent.removeLast();
    settings.setValue(QStringLiteral("files/recent"), recent);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = QSettings().value(QStringLiteral("files/recent")).toStringList();
    for (const QString &path : recent)
        m_recentMenu
            ->addAction(QFileInfo(path).fileName(), this, [this, path] { openMotion(path); })
            ->setToolTip(path);
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::showAbout()
{
    QMessageBox::about(
        this, tr("About MotionSketch"),
        tr("<b>MotionSketch %1</b><p>Draw a few stick-figure keyframes, find matching "
           "motion capture, and assemble it into new motion.</p>")
            .arg(QApplication::applicationVersion()));
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    QSettings().setValue(QStringLiteral("window/geometry"), saveGeometry());
    event->accept();
}

} // namespace ms
