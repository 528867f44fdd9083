// Issue 25's route table: each of Bandai dataset 1's walks and runs bent onto four routes drawn
// on the floor (RouteBend), first as captured (the route walked as far as the clip travels),
// then walked on along its own cycle until it covers the whole route (WalkCycle). Per route: how
// far along it the clips get, the pelvis's deviation from it (RMS and largest, metres, over the
// frames on the route), planted-foot sliding against the clip's own, the fastest joint against
// the clip's own, and the time to build.
//   bench_route [DATA_DIR]

#include "BenchData.h"
#include "compose/RouteBend.h"
#include "compose/TransitionQuality.h"
#include "compose/WalkCycle.h"
#include "io/MotionFile.h"
#include "motion/Units.h"

#include <QCoreApplication>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

using namespace ms;
using bench::median;

namespace {

struct Route
{
    const char *name;
    FloorRoute points;
};

std::vector<Route> routes()
{
    const double pi = std::numbers::pi;
    Route straight{"straight 10 m", {{0, 0}, {10, 0}}};
    Route s{"S curve (2 m either side, 10 m period)", {}};
    for (int k = 0; k <= 80; ++k)
        s.points.push_back({0.25 * k, 2 * std::sin(0.25 * k * 2 * pi / 10)});
    Route square{"square, 4 m sides, 90 degree corners",
                 {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}, {4, 0}}};
    Route spiral{"spiral, radius 1 to 4 m", {}};
    for (int k = 0; k <= 200; ++k) {
        const double a = k * 4 * pi / 200, r = 1 + 3.0 * k / 200;
        spiral.points.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return {straight, s, square, spiral};
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QString folder = benchDataRoot(argc, argv) + u"/bandai-namco"_qs;
    std::vector<Motion> clips;
    QStringList names;
    QDirIterator it(folder, {u"dataset-1_walk_*.bvh"_qs, u"dataset-1_run_*.bvh"_qs}, QDir::Files,
                    QDirIterator::Subdirectories);
    while (it.hasNext())
        names << it.next();
    names.sort();
    for (const QString &name : names)
        if (Result<Motion> m = MotionFile::loadFirst(name))
            clips.push_back(std::move(*m));
    if (clips.empty()) {
        std::fprintf(stderr, "bench_route: no Bandai walks or runs under %s\n", qPrintable(folder));
        return 1;
    }
    std::printf("%zu clips (dataset 1's walks and runs), each bent onto each route\n",
                clips.size());
    // Each clip's cycle, found once (what a Route needs only adds repetitions of it).
    std::vector<std::optional<WalkCycle::Cycle>> cycles;
    std::vector<double> findMs;
    for (const Motion &clip : clips) {
        QElapsedTimer timer;
        timer.start();
        cycles.push_back(WalkCycle::find(clip));
        findMs.push_back(timer.nsecsElapsed() * 1e-6);
    }
    for (const bool walkedOn : {false, true}) {
        std::printf("\n%s\n\n| %-38s | covered | rms m (median, worst) | max m (worst) | "
                    "sliding cm/fr (own) | fastest / own (worst) | ms (median, worst) |\n|%s|----"
                    "-----|-----------------------|---------------|---------------------|----------"
                    "-------------|--------------------|\n",
                    walkedOn ? "Walked on along each clip's own cycle to the route's end:"
                             : "One clip as captured:",
                    "route", std::string(40, '-').c_str());
        for (const Route &route : routes()) {
            const double length = RouteBend::lengthOf(route.points);
            std::vector<double> covered, rms, ms, sliding, own;
            double worstRms = 0, worstMax = 0, worstSpeed = 0, worstMs = 0;
            for (size_t c = 0; c < clips.size(); ++c) {
                const Motion &clip = clips[c];
                QElapsedTimer timer;
                timer.start();
                Motion walked = clip;
                double took = 0;
                if (walkedOn && cycles[c]) {
                    const double short_ = length - RouteBend::travelled(clip).back();
                    if (const Result<Motion> on = WalkCycle::repeated(
                            clip, *cycles[c], WalkCycle::timesFor(*cycles[c], short_)))
                        walked = *on;
                    took = findMs[c];
                }
                const Motion bent = RouteBend::bent(walked, route.points);
                took += timer.nsecsElapsed() * 1e-6;
                ms.push_back(took);
                worstMs = std::max(worstMs, took);
                const RouteBend::Deviation d = RouteBend::deviation(bent, route.points);
                // How much of the route the walk covers.
                covered.push_back(d.reached / length);
                rms.push_back(d.rms);
                worstRms = std::max(worstRms, d.rms);
                worstMax = std::max(worstMax, d.most);
                const double cm = 0.01 / lengthUnitOf(clip).meters;
                sliding.push_back(
                    measureTransition(bent, 0, bent.frameCount() - 1).footSlidingPerFrame / cm);
                own.push_back(
                    measureTransition(clip, 0, clip.frameCount() - 1).footSlidingPerFrame / cm);
                worstSpeed = std::max(worstSpeed, largestStep(bent) / largestStep(clip));
            }
            std::printf("| %-38s | %6.0f%% | %9.3f, %9.3f   | %13.3f | %8.3f (%8.3f)   | %9.2f "
                        "%11s | %8.2f, %8.2f |\n",
                        route.name, 100 * median(covered), median(rms), worstRms, worstMax,
                        median(sliding), median(own), worstSpeed, "", median(ms), worstMs);
        }
    }
    const auto found =
        std::count_if(cycles.begin(), cycles.end(), [](const auto &c) { return c.has_value(); });
    std::printf("\n%lld of %zu clips have a cycle to walk on (median cost %.3f).\n",
                static_cast<long long>(found), clips.size(), [&] {
                    std::vector<double> costs;
                    for (const auto &c : cycles)
                        if (c)
                            costs.push_back(c->cost.total());
                    return costs.empty() ? 0.0 : median(costs);
                }());
    std::printf("covered: the share of the route's length the walk travels (route lengths %.0f, "
                "%.0f, %.0f and %.0f m).\n",
                RouteBend::lengthOf(routes()[0].points), RouteBend::lengthOf(routes()[1].points),
                RouteBend::lengthOf(routes()[2].points), RouteBend::lengthOf(routes()[3].points));
    return 0;
}
