#pragma once

#include "motion/Motion.h"

#include <Eigen/Core>

#include <QList>

#include <vector>

namespace ms {

// A route drawn on the floor (issue 25's Floor Plan): points in metres, x and z of the
// output's own floor, y up. The motion's pelvis is to travel over these very points.
using FloorRoute = std::vector<Eigen::Vector2d>;

// Bends a clip's travel onto a route: the clip walks the way the route goes instead of the way
// the capture went. The clip's path over the floor (its pelvis, smoothed over a step so the
// sway of the steps stays its own) is laid along the route by arc length: each frame is turned
// about the vertical and slid so that its place on the path lands on the route's point as far
// along, facing along it (the route's corners rounded over kCornerMetres, the turn spread over
// the frames that pass them). A planted foot turns with its frame about the pelvis, a little
// each frame: on the demo walk bent round a right angle that slides it 0.11 cm a frame, and
// locking the feet (FootLock) made it worse (0.22: the ankle it pins rolls off the heel). The
// clip's own length says how far along the route it goes; past the route's end it goes on
// along the route's last direction.
class RouteBend
{
public:
    static Motion bent(const Motion &clip, const FloorRoute &route);
    // A frame whose pose is to stand at a point of the route: `at` metres along it.
    struct Pin
    {
        int frame = 0;
        double at = 0;
    };
    // The same with frames pinned to points of the route: one pin slides the whole walk along
    // the route until its frame stands there; between two pins the walk is stretched or
    // squeezed along the route to reach both (its feet then slide by as much), beyond the
    // first and last it goes on at its own pace. Pins out of frame order are left out.
    static Motion bent(const Motion &clip, const FloorRoute &route, std::vector<Pin> pins);

    // How far the pelvis's path over the floor strays from the route: root mean square and
    // largest, in metres, over the frames whose place along the route is within it.
    struct Deviation
    {
        double rms = 0, most = 0;
        int frames = 0;
        double reached = 0; // how far along the route the motion gets, in metres
    };
    static Deviation deviation(const Motion &motion, const FloorRoute &route);
    // The clip's path over the floor (x, z of its pelvis, in its own units), the steps' sway
    // smoothed out over kPathSmoothingSeconds: what is laid along a route.
    static std::vector<Eigen::Vector2d> floorPath(const Motion &clip);
    // Where the motion's pelvis stands over the floor at each frame, x and z in metres, as it
    // is (what is measured against a route, and drawn over it).
    static std::vector<Eigen::Vector2d> pelvisPath(const Motion &motion);
    // How far along the smoothed floor path each frame is, in metres from the first.
    static std::vector<double> travelled(const Motion &clip);
    // The route's length in metres.
    static double lengthOf(const FloorRoute &route);
    // The route's point `at` metres along it (on past its ends in their directions), and how
    // far along it the route comes closest to `point`; a route of fewer than two points has
    // its one point (or the origin) and 0.
    static Eigen::Vector2d pointAt(const FloorRoute &route, double at);
    static double closestAlong(const FloorRoute &route, const Eigen::Vector2d &point);
    // The route as a Route node keeps it, x0, z0, x1, z1, ... (an odd last number is left out),
    // and back.
    static FloorRoute fromNumbers(const QList<double> &xz);
    static QList<double> toNumbers(const FloorRoute &route);
    // How far frame's pelvis stands from the route's point `at` metres along it, in metres.
    static double distanceFromPin(const Motion &motion, int frame, const FloorRoute &route,
                                  double at);

    // The step's sway is taken out of the clip's path over this (the Gaussian's deviation).
    static constexpr double kPathSmoothingSeconds = 0.4;
    // A corner of the route is walked as a curve this far either side of it.
    static constexpr double kCornerMetres = 0.5;
};

} // namespace ms
