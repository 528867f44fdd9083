#include "ProjectSamples.h"

#include "graph/GraphJson.h"
#include "sketch/SketchFile.h"

namespace ms::test {

namespace {

ProjectResult sampleResult(int segment, int rank)
{
    ProjectResult r;
    r.path = u"dataset-1/%1_%2_%3.bvh"_qs.arg(segment == 0 ? u"walk"_qs : u"punch"_qs)
                 .arg(rank % 17)
                 .arg(rank);
    r.take = rank % 3;
    r.rank = rank;
    r.cost = 0.125 * rank + 1.0 / 3.0 * segment; // a double that needs all its digits
    r.startFrame = 10 * rank;
    r.endFrame = 10 * rank + 45;
    for (int k = 0; k < 3; ++k)
        r.matches.emplace_back(k, r.startFrame + 15 * k);
    return r;
}

} // namespace

Project sampleProject(const QString &databaseFolder, const QString &projectPath, int results)
{
    Project project;
    const Result<Sketch> sketch = SketchFile::read(
        QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/walk_then_punch.json"));
    project.setSketch(sketch ? *sketch : Sketch{});
    project.setDatabase(databaseFolder);
    for (int s = 0; s < project.segmentCount(); ++s) {
        std::vector<ProjectResult> list;
        for (int r = 1; r <= results; ++r)
            list.push_back(sampleResult(s, r));
        project.setResults(s, list);
        project.setChosen(s, sampleResult(s, 1 + s));
    }
    MotionGraph graph;
    const int a = *graph.addNode(NodeKind::Clip, {0, 0},
                                 {{u"path"_qs, sampleResult(0, 1).path}, {u"in"_qs, 5}});
    const int b = *graph.addNode(NodeKind::Clip, {0, 120},
                                 {{u"path"_qs, sampleResult(1, 2).path}, {u"out"_qs, 80}});
    const int c = *graph.addNode(NodeKind::Concatenate, {240, 60},
                                 {{u"blends"_qs, QVariant::fromValue(QList<int>{12})}});
    const int out = *graph.addNode(NodeKind::Output, {420.5, 60.25});
    (void)graph.connect({a, c, 0});
    (void)graph.connect({b, c, 1});
    (void)graph.connect({c, out, 0});
    project.setGraph(std::move(graph));
    project.setCurrentSegment(1);
    project.setPlayheadFrame(33);
    project.markSaved(projectPath);
    return project;
}

void mutateProject(Project &project, int step)
{
    Sketch sketch = project.sketch();
    if (!sketch.keyframes.empty()) {
        Stroke stroke;
        for (int i = 0; i < 40; ++i) {
            StrokePoint p;
            p.position = {100 + 0.25 * i + step % 7, 50 + 0.5 * i + step % 11};
            p.time = 16.5 * i;
            stroke.points.push_back(p);
        }
        sketch.keyframes[size_t(step) % sketch.keyframes.size()].strokes.push_back(stroke);
    }
    project.setSketch(std::move(sketch));
    const int segment = step % project.segmentCount();
    std::optional<ProjectResult> chosen = project.segments()[size_t(segment)].chosen;
    if (chosen) {
        chosen->rank = step;
        chosen->cost = step / 8.0;
        project.setChosen(segment, chosen);
    }
    project.setPlayheadFrame(step);
}

QString projectDifference(const Project &a, const Project &b)
{
    if (SketchFile::toJson(a.sketch()) != SketchFile::toJson(b.sketch()))
        return u"sketch"_qs;
    if (a.segmentCount() != b.segmentCount())
        return u"segment count %1 against %2"_qs.arg(a.segmentCount()).arg(b.segmentCount());
    for (int s = 0; s < a.segmentCount(); ++s) {
        const ProjectSegment &x = a.segments()[size_t(s)], &y = b.segments()[size_t(s)];
        if (x.chosen != y.chosen)
            return u"segment %1: chosen result"_qs.arg(s);
        if (x.results.size() != y.results.size())
            return u"segment %1: %2 results against %3"_qs.arg(s)
                .arg(x.results.size())
                .arg(y.results.size());
        for (size_t r = 0; r < x.results.size(); ++r)
            if (x.results[r] != y.results[r])
                return u"segment %1: result %2"_qs.arg(s).arg(r);
    }
    if (GraphJson::write(a.graph()) != GraphJson::write(b.graph()))
        return u"graph"_qs;
    if (a.databaseFolder() != b.databaseFolder())
        return u"database folder %1 against %2"_qs.arg(a.databaseFolder(), b.databaseFolder());
    if (a.catalogPath() != b.catalogPath())
        return u"catalog %1 against %2"_qs.arg(a.catalogPath(), b.catalogPath());
    if (a.currentSegment() != b.currentSegment())
        return u"current segment"_qs;
    if (a.playheadFrame() != b.playheadFrame())
        return u"playhead"_qs;
    return {};
}

} // namespace ms::test
