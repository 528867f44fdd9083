#include "GlSkeletonViewport.h"

#include "GlSkeletonView.h"
#include "SketchPoseView.h"

#include <QAction>
#include <QEvent>
#include <QHBoxLayout>

namespace ms {

GlSkeletonViewport::GlSkeletonViewport(QWidget *parent)
    : SkeletonViewport(parent), m_view(new GlSkeletonView(this)),
      m_sketch(new SketchPoseView(this)), m_sideBySideAction(new QAction(this))
{
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_sketch, 1);
    layout->addWidget(m_view, 1);
    m_sketch->hide();
    setFocusProxy(m_view);

    m_sideBySideAction->setCheckable(true);
    m_sideBySideAction->setShortcut(QKeySequence(Qt::Key_C));
    m_sideBySideAction->setShortcutContext(Qt::WidgetShortcut);
    updateAction();
    m_view->addAction(m_sideBySideAction);
    connect(m_sideBySideAction, &QAction::toggled, this, &GlSkeletonViewport::setSideBySide);
}

void GlSkeletonViewport::setFloorPaths(std::vector<Eigen::Vector2d> route,
                                       std::vector<Eigen::Vector2d> walked)
{
    m_view->setFloorPaths(std::move(route), std::move(walked));
}

void GlSkeletonViewport::setMotion(std::shared_ptr<const Motion> motion)
{
    // A comparison belongs to the motion it was matched in.
    m_comparison.reset();
    updateAction();
    const bool wasSideBySide = m_sideBySide;
    setSideBySide(false);
    m_resumeSideBySide = wasSideBySide; // the next comparison (a result played) shows at once
    m_savedCamera.reset();
    m_view->setMotion(std::move(motion));
}

const Motion *GlSkeletonViewport::motion() const
{
    return m_view->motion();
}

int GlSkeletonViewport::frame() const
{
    return m_view->frame();
}

double GlSkeletonViewport::yaw() const
{
    return m_view->yaw();
}

double GlSkeletonViewport::pitch() const
{
    return m_view->pitch();
}

QPointF GlSkeletonViewport::project(const Eigen::Vector3d &world) const
{
    return m_view->mapTo(this, m_view->project(world));
}

OrbitCamera GlSkeletonViewport::camera() const
{
    return m_savedCamera.value_or(m_view->camera());
}

void GlSkeletonViewport::setCamera(const OrbitCamera &camera)
{
    if (m_sideBySide)
        m_savedCamera = camera;
    else
        m_view->setCamera(camera);
}

void GlSkeletonViewport::setFrame(int frame)
{
    m_view->setFrame(frame);
}

void GlSkeletonViewport::frameMotion()
{
    m_view->frameMotion();
}

void GlSkeletonViewport::setComparison(std::optional<SketchComparison> comparison)
{
    m_comparison = std::move(comparison);
    updateAction();
    if (!m_comparison)
        setSideBySide(false);
    else if (m_sideBySide)
        showComparison();
    else if (m_resumeSideBySide)
        setSideBySide(true);
}

void GlSkeletonViewport::setSideBySide(bool on)
{
    m_resumeSideBySide = false;
    on = on && m_comparison.has_value();
    if (on == m_sideBySide)
        return;
    m_sideBySide = on;
    m_sideBySideAction->setChecked(on);
    if (on) {
        m_savedCamera = m_view->camera();
        m_sketch->show();
        showComparison();
    } else {
        m_sketch->hide();
        if (m_savedCamera)
            m_view->setCamera(*m_savedCamera);
        m_savedCamera.reset();
    }
}

void GlSkeletonViewport::showComparison()
{
    m_sketch->setComparison(*m_comparison);
    // The layout gives the 3D view its new width only later; the framing needs it now.
    layout()->activate();
    m_view->viewFromSketch(m_comparison->yaw, m_comparison->pitch, m_comparison->frame);
}

void GlSkeletonViewport::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        updateAction();
    SkeletonViewport::changeEvent(event);
}

// Disabled, the action says what would enable it.
void GlSkeletonViewport::updateAction()
{
    m_sideBySideAction->setText(tr("&Side by Side with Sketch"));
    m_sideBySideAction->setEnabled(m_comparison.has_value());
    m_sideBySideAction->setToolTip(
        m_comparison ? tr("The selected keyframe's sketch beside the matched pose, seen as the "
                          "sketch was read")
                     : tr("Play a matching clip of a drawn keyframe to compare the two; a clip "
                          "opened or composed has no sketch"));
}

} // namespace ms
