#pragma once

#include "sketch/SketchSynthesizer.h"

#include <QString>

#include <random>
#include <vector>

namespace ms {

// Drawings that are not a whole stick figure, as a new user makes them in the canvas (issue
// 23): figures drawn without their legs, an arm or both arms, and things that are no figure at
// all: a head on a line, a house, letters, an arrow, a zigzag with a stroke beside it, a
// scribble, random lines, two figures side by side. The recogniser should read the partial
// ones as partial figures and refuse the others with a reason; the refusal benchmark and tests
// draw them with the same hand as the figures.
class NonFigureSynthesizer
{
public:
    enum class Kind {
        NoLegs,
        NoLeftArm,
        NoRightArm,
        NoArms,
        HeadOnALine,
        House,
        Letters,
        Arrow,
        Zigzag,
        Scribble,
        RandomLines,
        TwoFigures,
    };
    static constexpr int kKinds = 12;
    static QString name(Kind kind);
    // A figure with limbs left out, which should be read as a partial figure.
    static bool isPartial(Kind kind);
    // The limbs a partial kind leaves out.
    static LimbsLeftOut leftOut(Kind kind);

    explicit NonFigureSynthesizer(quint32 seed, DrawingStyle style = {});

    // pose, other: body-frame poses for the kinds drawn from figures (the partial ones, two
    // figures); camera: where the drawing goes and how large (figureHeight) it is.
    std::vector<Stroke> draw(Kind kind, const StickPose &pose, const StickPose &other,
                             const SketchCamera &camera);

private:
    double uniform(double lo, double hi);
    Eigen::Vector2d around(const Eigen::Vector2d &centre, double size);
    std::vector<Stroke> letters(const Eigen::Vector2d &centre, double size);

    SketchSynthesizer m_hand;
    std::mt19937 m_random;
};

} // namespace ms
