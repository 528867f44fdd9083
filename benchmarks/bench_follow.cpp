// How far a composition follows the drawing and the timing it was sketched with (issue 22):
// for dataset 1 clips of Bandai Namco, three keyframes drawn by the synthesiser, read, searched
// with every take of the clip's content and style left out (of the search and the lifter),
// and composed as Generate composes them, with Follow drawing at 0 and 1. Per keyframe:
// fidelity, the delivered pose at its keyframe_frames entry fitted to the drawing's true 2D
// joints by the best orthographic camera (one for the query, or one per keyframe), in body
// heights; the timing error in frames. Per composition: foot sliding (cm per frame while a
// foot is planted) and the peak joint speed against the source clips' own peak.
// Two drawing families: the synthesiser's default hand, on which the recogniser was tuned,
// and a messier one kept out of all tuning.
//   bench_follow [DATA_DIR] [QUERIES] [FIGURE.svg]
// With FIGURE.svg it also draws one keyframe of the first query, one camera, default hand,
// whose pose the warp brings from over 3% to under 2% of the height off its drawing: the
// drawing beside the pose as found and as delivered (the README's picture).

#include "BenchData.h"
#include "compose/DrawingFit.h"
#include "compose/TransitionQuality.h"
#include "graph/AutoComposer.h"
#include "graph/ClipLoader.h"
#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"
#include "search/SearchEngine.h"
#include "sketch/DrawingView.h"
#include "sketch/SketchQuery.h"
#include "sketch/SketchSynthesizer.h"

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <set>

using namespace ms;

namespace {

struct Row
{
    std::vector<double> fidelity;
    std::vector<double> timing; // of the keys that the speed bound lets land on time
    int bounded = 0;            // keys the bound keeps off their time
    std::vector<double> late;   // and how far, in frames
    double sliding = 0, slidingSteps = 0;
    int compositions = 0, fasterThanSources = 0, failed = 0;
    double speedRatio = 0;            // the largest output peak over its sources' peak
    std::vector<double> overUnwarped; // each output's peak over the same at follow 0

    static double quantile(std::vector<double> v, double q)
    {
        if (v.empty())
            return 0;
        std::sort(v.begin(), v.end());
        return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
    }
    void print(const char *name) const
    {
        int onTime = 0;
        for (const double t : timing)
            onTime += t <= 1;
        std::printf(
            "| %-50s | %4zu | %6.2f%% | %6.2f%% | %5.1f | %5.1f%% | %5d | %5.1f | %6.3f | %4d/%-4d "
            "| %5.2f | %5.2f | %5.2f | %3d |\n",
            name, fidelity.size(), 100 * quantile(fidelity, 0.5), 100 * quantile(fidelity, 0.9),
            quantile(timing, 1.0), timing.empty() ? 0.0 : 100.0 * onTime / double(timing.size()),
            bounded, quantile(late, 0.5), slidingSteps ? sliding / slidingSteps : 0.0,
            fasterThanSources, compositions, speedRatio, quantile(overUnwarped, 0.5),
            quantile(overUnwarped, 1.0), failed);
    }
};

DrawnPose truthOf(const SketchJoints &joints, double figureHeight)
{
    DrawnPose pose;
    const Eigen::Vector2d pelvis = joints[size_t(toIndex(StickJoint::Pelvis))];
    for (const StickJoint j : kSketchJoints) {
        const Eigen::Vector2d p = (joints[size_t(toIndex(j))] - pelvis) / figureHeight;
        pose.joints[size_t(toIndex(j))] = {p.x(), -p.y()};
        pose.weights[size_t(toIndex(j))] = DrawnPose::kRead;
    }
    // A drawing made without the left-limb pen does not say which arm is the left one: either
    // reading of the truth counts.
    return pose;
}

// The fastest any joint of the body moves, in length units per second.
double peakSpeed(const Motion &m)
{
    return largestStep(m) * m.fps();
}

// One keyframe's drawing and the pose seen from the view that fits it best, in an SVG panel.
QString panel(const DrawnPose &drawing, const StickPose &pose, double x0, const QString &title)
{
    const DrawingFit fit = DrawingFit::best({pose}, {drawing});
    const DrawingFit::Key &key = fit.keys[0];
    const StickPose shown = asDrawn(pose, bodyHeight(pose));
    // Both moved so that their weighted centroids meet, as the fit measures them.
    Eigen::Vector2d pc = Eigen::Vector2d::Zero(), dc = Eigen::Vector2d::Zero();
    double weight = 0;
    for (size_t k = 0; k < size_t(kStickJointCount); ++k) {
        weight += key.drawing.weights[k];
        pc += key.drawing.weights[k] * fit.project(shown[k]);
        dc += key.drawing.weights[k] * key.drawing.joints[k];
    }
    pc /= std::max(weight, 1e-9);
    dc /= std::max(weight, 1e-9);
    auto drawn = [&](StickJoint j) { return key.drawing.at(j) - dc; };
    auto seen = [&](StickJoint j) {
        return Eigen::Vector2d(key.scale * (fit.project(shown[size_t(toIndex(j))]) - pc));
    };
    using S = StickJoint;
    const std::pair<S, S> bones[] = {{S::Head, S::Neck},        {S::Neck, S::Pelvis},
                                     {S::Neck, S::LeftElbow},   {S::LeftElbow, S::LeftWrist},
                                     {S::Neck, S::RightElbow},  {S::RightElbow, S::RightWrist},
                                     {S::Pelvis, S::LeftKnee},  {S::LeftKnee, S::LeftAnkle},
                                     {S::Pelvis, S::RightKnee}, {S::RightKnee, S::RightAnkle}};
    const double size = 250;
    auto at = [&](const Eigen::Vector2d &p) {
        return QStringLiteral("%1,%2")
            .arg(x0 + 160 + size * p.x(), 0, 'f', 1)
            .arg(190 - size * p.y(), 0, 'f', 1);
    };
    QString out;
    QTextStream svg(&out);
    auto figure = [&](auto place, const char *colour, double width) {
        for (const auto &[a, b] : bones)
            svg << "<polyline points=\"" << at(place(a)) << ' ' << at(place(b)) << "\" stroke=\""
                << colour << "\" stroke-width=\"" << width
                << "\" stroke-linecap=\"round\" fill=\"none\"/>\n";
        const Eigen::Vector2d head = place(S::Head);
        svg << "<circle cx=\"" << at(head).section(u',', 0, 0) << "\" cy=\""
            << at(head).section(u',', 1, 1) << "\" r=\"" << 0.045 * size << "\" stroke=\"" << colour
            << "\" stroke-width=\"" << width << "\" fill=\"none\"/>\n";
    };
    figure(drawn, "#b8b8b8", 9);
    figure(seen, "#d0473a", 3);
    svg << "<text x=\"" << x0 + 160 << "\" y=\"375\" text-anchor=\"middle\" "
        << "font-family=\"sans-serif\" font-size=\"14\">" << title
        << QStringLiteral(": %1% of the height off").arg(100 * key.error, 0, 'f', 1) << "</text>\n";
    return out;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QString bandai = benchDataRoot(argc, argv) + u"/bandai-namco/dataset"_qs;
    const int wanted = argc > 2 ? std::max(1, atoi(argv[2])) : 40;
    QString figure = argc > 3 ? QString::fromLocal8Bit(argv[3]) : QString();
    QTemporaryDir dir;
    const Result<MotionDatabase> db = indexedBandai(bandai, dir.filePath(u"bandai.sqlite"_qs));
    if (!db) {
        std::fprintf(stderr, "bench_follow: %s\n", qPrintable(db.error()));
        return 1;
    }
    std::vector<int> sources;
    for (int i = 0; i < db->motionCount(); ++i)
        if (db->motion(i).path.contains(u"dataset-1_"_qs) && db->motion(i).keyframes.size() >= 3)
            sources.push_back(i);
    std::vector<int> queries;
    for (int k = 0; k < wanted && k < int(sources.size()); ++k)
        queries.push_back(sources[size_t(k) * sources.size() / size_t(wanted)]);
    std::printf("%lld queries of dataset 1, three keyframes each, every take of the clip's "
                "content and style left out\n",
                qlonglong(queries.size()));

    DrawingStyle messy;
    messy.jitter = 0.01;
    messy.wobble = 0.02;
    messy.gap = 0.05;
    messy.overshoot = 0.05;
    messy.splitChance = 0.5;
    messy.mergeChance = 0.5;
    messy.headStyles = {0.3, 0.3, 0.2, 0.2};
    const DrawingStyle families[2] = {DrawingStyle{}, messy};
    const char *familyNames[2] = {"default hand", "messy hand (held out)"};
    const char *cameraNames[2] = {"one camera", "camera per keyframe"};
    Row rows[2][2][2]; // family, camera, follow
    ClipCache clips(db->folder());
    std::mt19937 random(2026);
    for (const int qi : queries) {
        const DatabaseMotion &source = db->motion(qi);
        // The clip's content and style: "dataset-1_walk_normal_".
        const QString family = source.path.section(u'/', -1).section(u'_', 0, 2) + u'_';
        SearchOptions search;
        search.top = 5;
        for (int i = 0; i < db->motionCount(); ++i)
            if (db->motion(i).path.section(u'/', -1).startsWith(family))
                search.exclude.insert(db->motion(i).path);
        const int n = int(source.keyframes.size());
        const int firstRow = source.firstKeyframe + n / 4;
        std::uniform_real_distribution<double> yawPick(0, 2 * std::numbers::pi);
        std::uniform_real_distribution<double> pitchPick(-20, 30);
        for (int f = 0; f < 2; ++f)
            for (int c = 0; c < 2; ++c) {
                SketchSynthesizer synthesizer{quint32(random()), families[f]};
                SketchCamera camera;
                camera.yaw = yawPick(random);
                camera.pitch = pitchPick(random) * std::numbers::pi / 180;
                Sketch sketch;
                std::vector<DrawnPose> truth;
                for (int k = 0; k < 3; ++k) {
                    const int key = std::min(n - 1, n / 4 + k * n / 4);
                    const int row = source.firstKeyframe + key;
                    if (c == 1) {
                        camera.yaw = yawPick(random);
                        camera.pitch = pitchPick(random) * std::numbers::pi / 180;
                    }
                    // One camera sees the body turn as the clip turns; a camera per keyframe
                    // sees each pose on its own.
                    const StickPose seen =
                        c == 0 ? db->keyframePose(row, firstRow) : db->keyframePose(row);
                    const SynthesisedKeyframe drawn = synthesizer.draw(seen, camera);
                    SketchKeyframe keyframe;
                    keyframe.time = source.keyframes[size_t(key)] / std::max(1.0, source.fps);
                    keyframe.strokes = drawn.strokes;
                    sketch.keyframes.push_back(keyframe);
                    truth.push_back(truthOf(drawn.joints, camera.figureHeight));
                }
                SketchQueryOptions reading;
                reading.excludeMotion = qi;
                static const PoseLifter lifter(*db);
                const Result<std::vector<Query>> q = SketchQuery::queries(sketch, lifter, reading);
                if (!q || q->size() != 1 || q->front().keyframes.size() != 3) {
                    for (int follow = 0; follow < 2; ++follow)
                        ++rows[f][c][follow].failed;
                    continue;
                }
                const std::vector<SearchResult> results =
                    SearchEngine::search(*db, (*q)[0], search);
                double unwarpedPeak = 0;
                std::vector<StickPose> unwarpedPoses;
                for (int follow = 0; follow < 2; ++follow) {
                    Row &row = rows[f][c][follow];
                    AutoComposeOptions options;
                    options.keyTimes = {(*q)[0].times()};
                    options.drawings = {(*q)[0].drawings()};
                    options.followDrawing = follow;
                    const Result<Composition> made =
                        AutoComposer::compose(*db, {results}, clips.loader(), options);
                    if (!made || made->segments.empty()) {
                        ++row.failed;
                        continue;
                    }
                    const Motion &out = made->motion->motion;
                    const HumanoidMap map = *HumanoidMap::detect(out);
                    std::vector<StickPose> poses;
                    std::vector<DrawnPose> drawings;
                    std::vector<double> frames, times;
                    for (const auto &[key, frame] : made->segments[0].keyFrames) {
                        poses.push_back(map.stickPose(worldPositions(out, frame)));
                        drawings.push_back(truth[size_t(key)]);
                        frames.push_back(frame);
                        times.push_back(sketch.keyframes[size_t(key)].time * out.fps());
                    }
                    if (follow == 0)
                        unwarpedPoses = poses;
                    if (!figure.isEmpty() && follow == 1 && f == 0 && c == 0 &&
                        unwarpedPoses.size() == poses.size())
                        for (size_t k = 0; k < poses.size() && !figure.isEmpty(); ++k) {
                            const double was =
                                DrawingFit::best({unwarpedPoses[k]}, {drawings[k]}).keys[0].error;
                            const double now =
                                DrawingFit::best({poses[k]}, {drawings[k]}).keys[0].error;
                            if (was < 0.03 || now > 0.02)
                                continue;
                            QFile file(figure);
                            if (file.open(QIODevice::WriteOnly | QIODevice::Text)) {
                                QTextStream svg(&file);
                                svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" "
                                       "height=\"400\" viewBox=\"0 0 640 400\">\n"
                                       "<rect width=\"640\" height=\"400\" fill=\"white\"/>\n"
                                       "<text x=\"320\" y=\"24\" text-anchor=\"middle\" "
                                       "font-family=\"sans-serif\" font-size=\"13\" "
                                       "fill=\"#555\">grey: the drawing; red: the pose, seen "
                                       "from the view that fits the drawing best</text>\n"
                                    << panel(drawings[k], unwarpedPoses[k], 0, u"As found"_qs)
                                    << panel(drawings[k], poses[k], 320, u"Follow drawing 100%"_qs)
                                    << "</svg>\n";
                                std::printf("figure: %s (query %d, keyframe %d)\n",
                                            qPrintable(figure), qi, int(k) + 1);
                            }
                            figure.clear();
                        }
                    if (c == 0) {
                        for (const DrawingFit::Key &k : DrawingFit::best(poses, drawings).keys)
                            row.fidelity.push_back(k.error);
                    } else {
                        for (const DrawingFit &fit : DrawingFit::each(poses, drawings))
                            row.fidelity.push_back(fit.keys[0].error);
                    }
                    // A key whose stretch from the one before needs more than 0.5-2x the clip's
                    // speed, or would move a joint faster than the clip ever does, is held off
                    // its time by the bound (the Warp says which), and so is every later one.
                    std::map<int, int> sourceFrame(made->segments[0].result.matches.begin(),
                                                   made->segments[0].result.matches.end());
                    std::set<int> held;
                    static const QRegularExpression heldNote(u"^keyframe (\\d+) plays "_qs);
                    for (const QString &note : made->motion->notes)
                        if (const QRegularExpressionMatch m = heldNote.match(note); m.hasMatch())
                            held.insert(m.captured(1).toInt() - 1);
                    bool allowed = true;
                    for (size_t k = 0; k < frames.size(); ++k) {
                        allowed = allowed && !held.count(int(k));
                        if (k > 0) {
                            const int q0 = made->segments[0].keyFrames[k - 1].first;
                            const int q1 = made->segments[0].keyFrames[k].first;
                            const double speed = (sourceFrame[q1] - sourceFrame[q0]) /
                                                 std::max(1e-9, times[k] - times[k - 1]);
                            allowed = allowed && speed >= 0.5 - 1e-9 && speed <= 2 + 1e-9;
                        }
                        if (allowed)
                            row.timing.push_back(
                                std::abs((frames[k] - frames[0]) - (times[k] - times[0])));
                        else {
                            ++row.bounded;
                            row.late.push_back(
                                std::abs((frames[k] - frames[0]) - (times[k] - times[0])));
                        }
                    }
                    const TransitionQuality whole = measureTransition(out, 0, out.frameCount() - 1);
                    row.sliding += whole.footSliding;
                    row.slidingSteps += whole.contactSteps;
                    const Result<Motion> clip =
                        clips.loader()(made->segments[0].path, made->segments[0].take);
                    const double own = clip ? peakSpeed(*clip) : 0;
                    const double peak = peakSpeed(out);
                    const double ratio = own > 0 ? peak / own : 0;
                    if (follow == 0)
                        unwarpedPeak = peak;
                    if (unwarpedPeak > 0)
                        row.overUnwarped.push_back(peak / unwarpedPeak);
                    row.speedRatio = std::max(row.speedRatio, ratio);
                    row.fasterThanSources += ratio > 1.001;
                    ++row.compositions;
                }
            }
    }
    std::printf(
        "\n| %-50s | %4s | %7s | %7s | %5s | %6s | %5s | %5s | %6s | %9s | %5s | %5s | "
        "%6s | %3s |\n|%s|------|---------|---------|-------|--------|-------|-------|------"
        "--|-----------|-------|-------|--------|-----|\n",
        "drawings, camera, follow", "keys", "fid med", "fid p90", "t max", "t <= 1", "bound",
        "late", "cm/fr", "faster", "speed", "/f0", "/f0 mx", "bad", std::string(52, '-').c_str());
    for (int f = 0; f < 2; ++f)
        for (int c = 0; c < 2; ++c)
            for (int follow = 0; follow < 2; ++follow)
                rows[f][c][follow].print(qPrintable(u"%1, %2, follow %3"_qs
                                                        .arg(QString::fromLatin1(familyNames[f]),
                                                             QString::fromLatin1(cameraNames[c]))
                                                        .arg(follow)));
    std::printf("\nfid: the delivered pose at each keyframe against the drawing's true joints "
                "(body heights); t: keyframe timing error (frames) where the speed bound (0.5-2x, "
                "no joint sped up past its clip's fastest) allows; "
                "bound: keys it keeps off their time; late: how far those are (median frames); "
                "cm/fr: planted-foot sliding; "
                "faster: compositions whose fastest joint outruns its clip's; speed: the largest "
                "such ratio; /f0: the fastest joint against the same composition's at follow 0, "
                "median and largest; bad: queries not read or not composed.\n");
    return 0;
}
