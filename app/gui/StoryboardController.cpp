#include "gui/StoryboardController.h"

#include "i18n/PhraseBreaks.h"

#include "SketchCanvas.h"
#include "StoryboardPanel.h"
#include "gui/SketchSearch.h"
#include "models/FrameNumbering.h"
#include "models/PoseKeyframe.h"
#include "sketch/SketchFile.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>

namespace ms {

StoryboardController::StoryboardController(StoryboardPanel *storyboard, SketchSearch *search,
                                           std::function<const MotionDatabase *()> database,
                                           QWidget *window)
    : QObject(window), m_storyboard(storyboard), m_search(search), m_database(std::move(database)),
      m_window(window)
{
    // Drawn or opened (a sketch file, a project), the storyboard is searched.
    auto searchSketch = [this] { m_search->sketchChanged(m_storyboard->sketch()); };
    connect(storyboard, &StoryboardPanel::sketchChanged, this, searchSketch);
    connect(storyboard, &StoryboardPanel::sketchReplaced, this, searchSketch);
    connect(storyboard, &StoryboardPanel::frameDropped, this, &StoryboardController::usePose);
}

bool StoryboardController::openSketch(const QString &path)
{
    const Result<Sketch> sketch = SketchFile::read(path);
    if (!sketch) {
        emit statusMessage(sketch.error(), 0);
        if (m_window->isVisible())
            QMessageBox::warning(m_window, tr("Cannot open sketch"),
                                 PhraseBreaks::wrapped(sketch.error()));
        return false;
    }
    m_storyboard->setSketch(*sketch);
    m_search->searchNow();
    return true;
}

bool StoryboardController::usePose(const FrameReference &frame)
{
    const Result<StickPose> pose = PoseKeyframe::poseOf(frame, m_database());
    if (!pose) {
        emit statusMessage(pose.error(), 0);
        if (m_window->isVisible())
            QMessageBox::warning(m_window, tr("Cannot use this pose"),
                                 PhraseBreaks::wrapped(pose.error()));
        return false;
    }
    const QString name = QFileInfo(frame.motion).completeBaseName();
    const QString frameText = FrameNumbering::text(frame.frame);
    m_storyboard->insertKeyframe(
        PoseKeyframe::fromPose(*pose, SketchCanvas::canvasRect().size()),
        [name, number = frame.frame] {
            return tr("Pose of %1, frame %2").arg(name, FrameNumbering::text(number));
        });
    emit statusMessage(tr("Keyframe %1 is the pose of %2 at frame %3: edit it like a drawing, "
                          "the search follows")
                           .arg(m_storyboard->currentKeyframe() + 1)
                           .arg(name, frameText),
                       8000);
    return true;
}

void StoryboardController::addFileActions(QMenu *file)
{
    file->addAction(tr("Open &Sketch…"), this, &StoryboardController::chooseSketchFile);
    file->addAction(tr("Save Sketch &As…"), QKeySequence::SaveAs, this,
                    &StoryboardController::saveSketch);
}

void StoryboardController::chooseSketchFile()
{
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Open Sketch"), {},
                                                      tr("Sketches (*.json);;All files (*)"));
    if (!path.isEmpty())
        openSketch(path);
}

void StoryboardController::saveSketch()
{
    const QString path =
        QFileDialog::getSaveFileName(m_window, tr("Save Sketch"), {}, tr("Sketches (*.json)"));
    if (path.isEmpty())
        return;
    if (const Status saved = SketchFile::write(m_storyboard->sketch(), path); !saved)
        QMessageBox::warning(m_window, tr("Cannot save sketch"),
                             PhraseBreaks::wrapped(saved.error()));
    else
        emit statusMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
}

} // namespace ms
