#pragma once

#include "SketchComparison.h"

#include <QWidget>

#include <optional>

namespace ms {

// A keyframe drawing as the search read it: the strokes in pencil grey on paper, the
// recognised stick figure over them (left limbs blue, right red, as in the 3D view), fitted
// to the widget. The left half of the viewport's side-by-side mode.
class SketchPoseView : public QWidget
{
    Q_OBJECT
public:
    explicit SketchPoseView(QWidget *parent = nullptr);

    // The strokes and the figure; the figure is recognised from the strokes when the
    // comparison carries none.
    void setComparison(const SketchComparison &comparison);
    const std::optional<SketchJoints> &figure() const { return m_figure; }

    QSize sizeHint() const override { return {320, 480}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    SketchComparison m_comparison;
    std::optional<SketchJoints> m_figure;
};

} // namespace ms
