#include "cli/Cli.h"
#include "cli/DeliveryOptions.h"
#include "cli/SketchInput.h"

#include "compose/RouteBend.h"
#include "database/MotionDatabase.h"
#include "graph/AutoComposer.h"
#include "io/LibraryPath.h"
#include "io/MotionFile.h"
#include "project/ProjectFile.h"
#include "search/SearchEngine.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>

#include <cmath>
#include <map>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(Cli)
};

void printText(QTextStream &out, const Composition &composition)
{
    for (size_t s = 0; s < composition.segments.size(); ++s) {
        const SegmentChoice &c = composition.segments[s];
        out << Tr::tr("segment %1: %2%3, result %4, cost %5, matched frames %6-%7, plays %8-%9\n")
                   .arg(s + 1)
                   .arg(c.path, c.label.isEmpty() ? QString() : u" ["_qs + c.label + u']')
                   .arg(c.candidate + 1)
                   .arg(c.result.cost, 0, 'f', 4)
                   .arg(c.result.startFrame)
                   .arg(c.result.endFrame)
                   .arg(c.first)
                   .arg(c.last);
        if (s + 1 >= composition.segments.size())
            continue;
        const JunctionChoice &j = composition.junctions[s];
        out << Tr::tr("  then a blend of %1 frames%2: largest jump %3 (the clips' own largest step "
                      "%4, a hard cut's %5), foot sliding %6 per frame\n")
                   .arg(j.blendFrames)
                   .arg(j.continuous ? QString() : Tr::tr(" (not continuous)"))
                   .arg(j.quality.largestJump, 0, 'f', 2)
                   .arg(j.ownStep, 0, 'f', 2)
                   .arg(j.hardCutJump, 0, 'f', 2)
                   .arg(j.quality.footSlidingPerFrame, 0, 'f', 2);
    }
}

} // namespace

int Cli::compose(const QStringList &arguments)
{
    QStringList args = arguments;
    QString folder, catalog, sketch, outPath, topText, projectPath, weightText, marginText,
        wholeActions, followTiming, followDrawing;
    QStringList excluded;
    for (QString value; takeOption(args, u"--exclude"_qs, value) && !value.isEmpty(); value.clear())
        excluded << value;
    DeliveryOptions delivery;
    if (const QString why = takeDeliveryOptions(args, delivery); !why.isEmpty())
        return fail(why);
    if (!takeOption(args, u"--db"_qs, folder) || !takeOption(args, u"--catalog"_qs, catalog) ||
        !takeOption(args, u"--sketch"_qs, sketch) || !takeOption(args, u"--out"_qs, outPath) ||
        !takeOption(args, u"--top"_qs, topText) ||
        !takeOption(args, u"--project"_qs, projectPath) ||
        !takeOption(args, u"--transition-weight"_qs, weightText) ||
        !takeOption(args, u"--margin"_qs, marginText) ||
        !takeOption(args, u"--whole-actions"_qs, wholeActions) ||
        !takeOption(args, u"--follow-timing"_qs, followTiming) ||
        !takeOption(args, u"--follow-drawing"_qs, followDrawing))
        return fail(Tr::tr("an option is missing its value"));
    if (folder.isEmpty() || sketch.isEmpty() || outPath.isEmpty() || !args.isEmpty())
        return fail(
            Tr::tr("usage: compose --db DIR --sketch FILE --out OUT.(bvh|fbx|glb) [--top K] "
                   "[--transition-weight W] [--margin SECONDS] [--whole-actions on|off] "
                   "[--follow-timing on|off] "
                   "[--follow-drawing 0..1] "
                   "[--exclude PATH] [--catalog FILE] "
                   "[--project OUT.msproj] [--rig CHARACTER] [--fps N] [--frames FIRST-LAST] "
                   "[--units cm|m] [--up y|z] [--root keep|origin|in-place [--root-bone]]"));
    AutoComposeOptions options;
    bool ok = true;
    if (!topText.isEmpty() && ((options.top = topText.toInt(&ok)) < 1 || !ok))
        return fail(Tr::tr("--top takes a positive number"));
    // The upper bounds are far past any useful setting; they are there so that a slip ("1e9",
    // frames typed for seconds) is refused instead of quietly composing something else.
    if (!weightText.isEmpty() &&
        (!std::isfinite(options.transitionWeight = weightText.toDouble(&ok)) || !ok ||
         options.transitionWeight < 0 || options.transitionWeight > 100))
        return fail(Tr::tr("--transition-weight takes a number from 0 to 100 (got \"%1\")")
                        .arg(weightText));
    if (!marginText.isEmpty() &&
        (!std::isfinite(options.marginSeconds = marginText.toDouble(&ok)) || !ok ||
         options.marginSeconds < 0 || options.marginSeconds > 60))
        return fail(Tr::tr("--margin takes seconds from 0 to 60 (got \"%1\")").arg(marginText));
    // The switches: on unless given off.
    for (const auto &[name, value] : {std::pair{u"--whole-actions"_qs, &wholeActions},
                                      std::pair{u"--follow-timing"_qs, &followTiming}})
        if (!value->isEmpty() && *value != u"on" && *value != u"off")
            return fail(Tr::tr("%1 takes on or off (got \"%2\")").arg(name, *value));
    if (wholeActions == u"off")
        options.wholeActionSeconds = 0;
    options.followTiming = followTiming != u"off";
    if (!followDrawing.isEmpty() &&
        (!std::isfinite(options.followDrawing = followDrawing.toDouble(&ok)) || !ok ||
         options.followDrawing < 0 || options.followDrawing > 1))
        return fail(
            Tr::tr("--follow-drawing takes a number from 0 to 1 (got \"%1\")").arg(followDrawing));
    if (const QString why = exportProblem(outPath); !why.isEmpty())
        return fail(why);
    if (const QString note = ignoredOptions(delivery, outPath); !note.isEmpty())
        err() << "motionsketch-cli: " << note << Qt::endl;
    const Result<std::shared_ptr<const Character>> character = deliveryCharacter(delivery);
    if (!character)
        return fail(character.error());
    options.character = *character;

    const Result<MotionDatabase> db = openDatabase(folder, catalog);
    if (!db)
        return fail(db.error());
    // The library's own clips are the user's data: a composition never goes over one.
    if (db->holdsFile(QDir(db->folder()).relativeFilePath(QFileInfo(outPath).absoluteFilePath())) ||
        db->holdsFile(LibraryPath::placeInside(db->folder(), outPath)))
        return fail(Tr::tr("%1 is a clip of the motion database: write the composition "
                           "elsewhere")
                        .arg(outPath));
    const Result<SketchInput> input = SketchInput::read(sketch, *db, err());
    if (!input)
        return fail(input.error());

    QElapsedTimer timer;
    timer.start();
    SearchOptions search;
    search.top = options.top;
    search.exclude = databasePaths(db->folder(), excluded);
    warnAboutSearch(*db, search.exclude);
    std::vector<std::vector<SearchResult>> results;
    for (const Query &query : input->queries) {
        results.push_back(SearchEngine::search(*db, query, search));
        options.keyTimes.push_back(query.times());
        options.drawings.push_back(query.drawings());
    }
    options.sketchKeyframes = input->segments;
    // A route drawn on the floor: the motion travels it, where the route says, in the file's
    // own floor coordinates (so not moved to the origin after).
    const FloorPath &route = input->sketch.path;
    options.route = route;
    if (!route.empty() && delivery.file.root == RootMotion::Origin) {
        delivery.file.root = RootMotion::Keep;
        err() << "motionsketch-cli: "
              << Tr::tr("the sketch's path says where the motion goes: it is not moved to "
                        "the origin")
              << Qt::endl;
    }
    const double searchMs = timer.nsecsElapsed() * 1e-6;
    ClipCache clips(db->folder());
    Result<Composition> composition = AutoComposer::compose(*db, results, clips.loader(), options);
    if (!composition)
        return fail(composition.error());
    const double composeMs = timer.nsecsElapsed() * 1e-6 - searchMs;
    for (const QString &note : composition->motion->notes)
        err() << "motionsketch-cli: " << note << Qt::endl;
    Motion motion = composition->motion->motion;
    motion.setName(QFileInfo(outPath).completeBaseName());
    // Where each sketch keyframe's pose plays in the output (pins, keyframe_frames).
    std::map<int, int> frameOfKeyframe;
    for (const PlacedKeyframe &placed : composition->motion->keyFrames)
        if (placed.keyframe >= 0)
            frameOfKeyframe[placed.keyframe] = placed.frame;
    const double routeLength = RouteBend::lengthOf(route.points);
    // What the export options made of it (frame rate, range, root) is what is reported written.
    Motion written;
    if (const Status saved = MotionFile::save(motion, outPath, delivery.file, &written); !saved)
        return fail(saved.error());
    if (!projectPath.isEmpty()) {
        // What the app's "Generate" leaves: the sketch, each segment's results and choice, the
        // graph, the database; opened in the app it plays the motion just written.
        Project project;
        project.setSketch(input->sketch);
        project.setDatabase(db->folder(), catalog);
        for (size_t s = 0; s < results.size(); ++s)
            project.setResults(int(s), *db, results[s]);
        project.applyComposition(*db, *composition);
        project.setExportOptions(delivery.file);
        if (const Status saved = ProjectFile::write(project, projectPath); !saved)
            return fail(saved.error());
    }

    if (json()) {
        QJsonObject o = composition->toJson();
        QJsonArray segments = o[u"segments"_qs].toArray();
        for (qsizetype s = 0; s < segments.size(); ++s) {
            QJsonObject segment = segments[s].toObject();
            QJsonArray keyframes;
            for (const int k : input->segments[size_t(s)])
                keyframes.append(k);
            segment[u"keyframes"_qs] = keyframes;
            // The largest turn of a joint the segment's Warp made to follow the drawings.
            const SegmentChoice &choice = composition->segments[size_t(s)];
            const GraphEvaluation warp = composition->graph.lastEvaluation(choice.warpNode);
            segment[u"largest_pose_change_degrees"_qs] =
                choice.warpNode && warp.result ? warp.result->poseChange : 0.0;
            segments[s] = segment;
        }
        o[u"segments"_qs] = segments;
        // Where each sketch keyframe's pose plays in the output (null: left out or unmatched).
        QJsonArray keyframeFrames;
        for (int k = 0; k < input->keyframeCount; ++k) {
            const auto it = frameOfKeyframe.find(k);
            keyframeFrames.append(it == frameOfKeyframe.end() ? QJsonValue()
                                                              : QJsonValue(it->second));
        }
        o[u"keyframe_frames"_qs] = keyframeFrames;
        if (!route.empty()) {
            // How far the written motion's pelvis strays from the route, in metres.
            const RouteBend::Deviation d = RouteBend::deviation(written, route.points);
            // Each pinned keyframe: how far its pose stands from its pin, in metres.
            QJsonArray pinned;
            for (const FloorPath::Pin &pin : route.pins) {
                const auto it = frameOfKeyframe.find(pin.keyframe);
                QJsonObject p{{u"keyframe"_qs, pin.keyframe}, {u"at"_qs, pin.at}};
                p[u"distance"_qs] =
                    it == frameOfKeyframe.end()
                        ? QJsonValue()
                        : QJsonValue(RouteBend::distanceFromPin(motion, it->second, route.points,
                                                                pin.at * routeLength));
                pinned.append(p);
            }
            o[u"path"_qs] =
                QJsonObject{{u"deviation_rms"_qs, d.rms},      {u"deviation_max"_qs, d.most},
                            {u"frames_on_route"_qs, d.frames}, {u"reached"_qs, d.reached},
                            {u"route_length"_qs, routeLength}, {u"pins"_qs, pinned}};
        }
        o[u"follow_timing"_qs] = options.followTiming;
        o[u"follow_drawing"_qs] = options.followDrawing;
        o[u"output"_qs] = outPath;
        // frames and fps above are the composition's (its segments' frames count in them).
        o[u"written"_qs] = QJsonObject{{u"frames"_qs, written.frameCount()},
                                       {u"fps"_qs, written.fps()},
                                       {u"joints"_qs, written.jointCount()}};
        o[u"export"_qs] = delivery.file.toJson();
        if (!projectPath.isEmpty())
            o[u"project"_qs] = projectPath;
        o[u"search_ms"_qs] = searchMs;
        o[u"compose_ms"_qs] = composeMs;
        printJson(o);
        return 0;
    }
    printText(out(), *composition);
    out() << Tr::tr("wrote %1: %2 frames at %3 fps (search %4 ms, composition %5 ms)\n")
                 .arg(outPath)
                 .arg(written.frameCount())
                 .arg(written.fps())
                 .arg(searchMs, 0, 'f', 1)
                 .arg(composeMs, 0, 'f', 1);
    out().flush();
    return 0;
}

} // namespace ms
