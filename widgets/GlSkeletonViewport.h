#pragma once

#include "OrbitCamera.h"
#include "SkeletonViewport.h"

#include <optional>

class QAction;

namespace ms {

class GlSkeletonView;
class SketchPoseView;

// The OpenGL viewport as the main window sees it: the GlSkeletonView, and in side-by-side
// mode the selected keyframe's sketch beside it, with the 3D view looking at the matched pose
// from the view the sketch was read from (so the drawing and the pose can be compared).
// Leaving side-by-side brings the camera back to where it was.
class GlSkeletonViewport : public SkeletonViewport
{
    Q_OBJECT
public:
    explicit GlSkeletonViewport(QWidget *parent = nullptr);

    void setMotion(std::shared_ptr<const Motion> motion) override;
    const Motion *motion() const override;
    int frame() const override;
    double yaw() const override;
    double pitch() const override;
    QPointF project(const Eigen::Vector3d &world) const override;
    // In side-by-side mode, the camera it will come back to, not the sketch's view.
    OrbitCamera camera() const override;
    void setCamera(const OrbitCamera &camera) override;

    void setFloorPaths(std::vector<Eigen::Vector2d> route,
                       std::vector<Eigen::Vector2d> walked) override;

    bool supportsComparison() const override { return true; }
    // A new comparison (or none) for the shown motion; shown at once in side-by-side mode.
    void setComparison(std::optional<SketchComparison> comparison) override;
    const std::optional<SketchComparison> &comparison() const { return m_comparison; }
    bool sideBySide() const { return m_sideBySide; }
    QAction *sideBySideAction() const override { return m_sideBySideAction; }

    GlSkeletonView *glView() const { return m_view; }
    SketchPoseView *sketchView() const { return m_sketch; }

    QSize sizeHint() const override { return {640, 480}; }

public slots:
    void setFrame(int frame) override;
    void frameMotion() override;
    void setSideBySide(bool on);

protected:
    void changeEvent(QEvent *event) override; // LanguageChange: the action's texts

private:
    void showComparison();
    void updateAction();

    GlSkeletonView *m_view;
    SketchPoseView *m_sketch;
    QAction *m_sideBySideAction;
    std::optional<SketchComparison> m_comparison;
    bool m_sideBySide = false;
    bool m_resumeSideBySide = false;          // on when the motion changed under it
    std::optional<OrbitCamera> m_savedCamera; // the camera before side-by-side
};

} // namespace ms
