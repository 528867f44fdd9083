#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ms {

// A drawn head: its centre is the figure's Head joint, its size tells a nose from a neck.
struct DrawnHead
{
    Eigen::Vector2d center{0, 0};
    double radius = 0;
};

// One line tried as the head; ink -1 (and no head) is the reading of a figure without one.
struct HeadChoice
{
    int ink = -1;
    std::optional<DrawnHead> head;
    double likeness = 0;
};

// The head among the lines of a drawing, whichever stroke it was: a circle, an open loop or a
// scribble, small against the figure. The likeliest is not always it (an arm with the hand on
// the hip is a loop too), so it offers the likeliest few and the recogniser reads the figure
// with each; and the nose tick on a head, which tells where the face points.
class HeadFinder
{
public:
    // lines: the drawing's strokes, resampled, dots left out; scale: the figure's size, which
    // sets every tolerance. The lines must outlive the finder.
    HeadFinder(const std::vector<std::vector<Eigen::Vector2d>> &lines, double scale);

    // The most head-like lines, likeliest first, at most count of them.
    std::vector<HeadChoice> candidates(size_t count) const;
    // A head drawn first is the whole drawing, too big against itself to pass for a head: it
    // would be one on a figure several times its size. Whether that is all there is.
    bool onlyAHead() const;
    // The line that is the nose on choice's head (a short straight tick leaving its outline
    // and touching nothing else), or -1; facing is the image direction it points, -1 left,
    // +1 right, 0 without one.
    int noseTick(const HeadChoice &choice, int &facing) const;

    // How much a line looks like a head, 0 for not at all, about 1 for a closed circle; head
    // is then where it sits.
    static double likeness(const std::vector<Eigen::Vector2d> &points, double scale,
                           DrawnHead &head);

private:
    const std::vector<std::vector<Eigen::Vector2d>> &m_lines;
    std::vector<double> m_lengths;
    double m_scale;
};

} // namespace ms
