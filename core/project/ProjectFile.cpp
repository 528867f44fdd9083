#include "project/ProjectFile.h"

#include "graph/GraphJson.h"
#include "sketch/SketchFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>

#include <cmath>

namespace ms {

namespace {

constexpr int kVersion = 1;
const QString kFormatTag = u"motionsketch-project"_qs;

// What a project within the limits can legitimately hold: a full sketch (SketchFile allows
// about seven million values, a million of them point arrays) plus results lists and a graph.
// Counted on the raw bytes before QJsonDocument spends some 16 bytes per number and 150 per
// container on them.
constexpr qint64 kMaxValues = 8'000'000;
constexpr qint64 kMaxContainers = 3'200'000;
constexpr qint64 kMaxMatches = 1000; // per result: more than any segment has keyframes

// Tr::tr, not a free Tr::tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(ProjectFile)
};

struct Census
{
    qint64 values = 0;
    qint64 containers = 0;
};

// Strings are skipped whole (escapes too), everything else between delimiters is one value.
Census takeCensus(const QByteArray &json)
{
    Census census;
    const qsizetype n = json.size();
    for (qsizetype i = 0; i < n; ++i) {
        const char c = json[i];
        if (c == '"') {
            ++census.values;
            for (++i; i < n && json[i] != '"'; ++i)
                if (json[i] == '\\')
                    ++i;
        } else if (c == '[' || c == '{') {
            ++census.values;
            ++census.containers;
        } else if (c == ',' || c == ':' || c == ']' || c == '}' || c == ' ' || c == '\n' ||
                   c == '\r' || c == '\t') {
            continue;
        } else {
            ++census.values;
            while (i + 1 < n && !QByteArrayView(",:]} \n\r\t").contains(json[i + 1]))
                ++i;
        }
    }
    return census;
}

std::optional<int> wholeNumber(const QJsonValue &v, int minimum)
{
    if (!v.isDouble())
        return std::nullopt;
    const double d = v.toDouble();
    if (d != std::floor(d) || d < minimum || d > 2147483647.0)
        return std::nullopt;
    return int(d);
}

// Relative to the project file's folder when the project has a place and the path can be
// reached from it (on Windows, not across drives).
QString storedPath(const QString &path, const QString &projectPath)
{
    if (projectPath.isEmpty())
        return path;
    const QString relative = QFileInfo(projectPath).absoluteDir().relativeFilePath(path);
    return QDir::isRelativePath(relative) ? relative : path;
}

class Reader
{
public:
    Reader(QString projectPath, ClipLoader loader)
        : m_projectPath(std::move(projectPath)), m_loader(std::move(loader))
    {
    }
    Result<OpenedProject> run(const QJsonObject &root);

private:
    bool fail(const QString &message)
    {
        m_error = message;
        return false;
    }
    bool readDatabase(const QJsonValue &value);
    bool readResult(const QJsonValue &value, const QString &where, ProjectResult &result);
    bool readSegments(const QJsonValue &value);
    bool readUi(const QJsonValue &value);
    bool readDelivery(const QJsonObject &root);
    std::optional<QString> readPath(const QJsonObject &o, const QString &key, const QString &where);
    QString resolve(const QString &stored, const QString &absolute, bool folder) const;

    QString m_projectPath;
    ClipLoader m_loader;
    OpenedProject m_opened;
    QString m_error;
};

std::optional<QString> Reader::readPath(const QJsonObject &o, const QString &key,
                                        const QString &where)
{
    const QJsonValue v = o.value(key);
    if (v.isUndefined())
        return QString();
    if (!v.isString()) {
        fail(Tr::tr("%1: \"%2\" is not a text").arg(where, key));
        return std::nullopt;
    }
    const QString path = v.toString();
    if (path.size() > ProjectFile::kMaxPathLength) {
        fail(Tr::tr("%1: \"%2\" is %3 characters long (at most %4)")
                 .arg(where, key)
                 .arg(path.size())
                 .arg(ProjectFile::kMaxPathLength));
        return std::nullopt;
    }
    if (path.contains(QChar(0))) {
        fail(Tr::tr("%1: \"%2\" holds a NUL character").arg(where, key));
        return std::nullopt;
    }
    return path;
}

// The first of the stored (perhaps relative) and the absolute path that exists; when neither
// does, the stored one resolved, which is what "where did it go?" shows.
QString Reader::resolve(const QString &stored, const QString &absolute, bool folder) const
{
    auto there = [folder](const QString &path) {
        const QFileInfo info(path);
        return folder ? info.isDir() : info.isFile();
    };
    QString resolved = stored;
    if (!stored.isEmpty() && QDir::isRelativePath(stored)) {
        const QDir base =
            m_projectPath.isEmpty() ? QDir::current() : QFileInfo(m_projectPath).absoluteDir();
        resolved = QDir::cleanPath(base.absoluteFilePath(stored));
    }
    if (resolved.isEmpty() || there(resolved))
        return resolved.isEmpty() ? absolute : resolved;
    if (!absolute.isEmpty() && there(absolute))
        return absolute;
    return resolved;
}

bool Reader::readDatabase(const QJsonValue &value)
{
    if (value.isUndefined())
        return true;
    if (!value.isObject())
        return fail(Tr::tr("\"database\" is not an object"));
    const QJsonObject o = value.toObject();
    const QString where = Tr::tr("database");
    const std::optional<QString> folder = readPath(o, u"folder"_qs, where);
    const std::optional<QString> absoluteFolder = readPath(o, u"absolute_folder"_qs, where);
    const std::optional<QString> catalog = readPath(o, u"catalog"_qs, where);
    const std::optional<QString> absoluteCatalog = readPath(o, u"absolute_catalog"_qs, where);
    if (!folder || !absoluteFolder || !catalog || !absoluteCatalog)
        return false;
    if ((!absoluteFolder->isEmpty() && QDir::isRelativePath(*absoluteFolder)) ||
        (!absoluteCatalog->isEmpty() && QDir::isRelativePath(*absoluteCatalog)))
        return fail(Tr::tr("database: an \"absolute_\" path is relative"));
    if (folder->isEmpty() && absoluteFolder->isEmpty())
        return catalog->isEmpty() && absoluteCatalog->isEmpty()
                   ? true
                   : fail(Tr::tr("database: a catalog but no folder"));
    const QString resolvedFolder = resolve(*folder, *absoluteFolder, true);
    const bool found = QFileInfo(resolvedFolder).isDir();
    QString resolvedCatalog;
    if (!catalog->isEmpty() || !absoluteCatalog->isEmpty())
        resolvedCatalog = resolve(*catalog, *absoluteCatalog, false);
    m_opened.project.setDatabase(resolvedFolder, resolvedCatalog);
    if (!found)
        m_opened.missingDatabase = resolvedFolder;
    return true;
}

bool Reader::readResult(const QJsonValue &value, const QString &where, ProjectResult &result)
{
    if (!value.isObject())
        return fail(Tr::tr("%1: not an object").arg(where));
    const QJsonObject o = value.toObject();
    const std::optional<QString> path = readPath(o, u"path"_qs, where);
    if (!path)
        return false;
    if (path->isEmpty())
        return fail(Tr::tr("%1: no \"path\"").arg(where));
    result.path = *path;
    struct Field
    {
        const char16_t *key;
        int *target;
        int minimum;
        bool required;
    };
    int start = 0, end = 0;
    const Field fields[] = {{u"take", &result.take, 0, false},
                            {u"rank", &result.rank, 0, false},
                            {u"start_frame", &start, 0, true},
                            {u"end_frame", &end, 0, true}};
    for (const Field &f : fields) {
        const QString key = QString::fromUtf16(f.key);
        const QJsonValue v = o.value(key);
        if (v.isUndefined() && !f.required)
            continue;
        const std::optional<int> n = wholeNumber(v, f.minimum);
        if (!n)
            return fail(Tr::tr("%1: \"%2\" is not a whole number of at least %3")
                            .arg(where, key)
                            .arg(f.minimum));
        *f.target = *n;
    }
    if (end < start)
        return fail(Tr::tr("%1: the matched span ends (frame %2) before it starts (frame %3)")
                        .arg(where)
                        .arg(end)
                        .arg(start));
    result.startFrame = start;
    result.endFrame = end;
    const QJsonValue cost = o.value(u"cost"_qs);
    if (!cost.isUndefined()) {
        if (!cost.isDouble() || !std::isfinite(cost.toDouble()))
            return fail(Tr::tr("%1: \"cost\" is not a finite number").arg(where));
        result.cost = cost.toDouble();
    }
    const QJsonValue matches = o.value(u"matches"_qs);
    if (matches.isUndefined())
        return true;
    if (!matches.isArray())
        return fail(Tr::tr("%1: \"matches\" is not a list").arg(where));
    const QJsonArray list = matches.toArray();
    if (list.size() > kMaxMatches)
        return fail(
            Tr::tr("%1: %2 matches (at most %3)").arg(where).arg(list.size()).arg(kMaxMatches));
    result.matches.reserve(size_t(list.size()));
    for (qsizetype m = 0; m < list.size(); ++m) {
        const QJsonArray pair = list.at(m).toArray();
        const std::optional<int> query = wholeNumber(pair.at(0), 0);
        const std::optional<int> frame = wholeNumber(pair.at(1), 0);
        if (pair.size() != 2 || !query || !frame)
            return fail(Tr::tr("%1, match %2: not a pair of a keyframe and a frame number")
                            .arg(where)
                            .arg(m + 1));
        result.matches.emplace_back(*query, *frame);
    }
    return true;
}

bool Reader::readSegments(const QJsonValue &value)
{
    Project &project = m_opened.project;
    if (value.isUndefined())
        return true;
    if (!value.isArray())
        return fail(Tr::tr("\"segments\" is not a list"));
    const QJsonArray segments = value.toArray();
    if (segments.size() != project.segmentCount())
        return fail(Tr::tr("%1 segments of choices, but the sketch has %2 segments")
                        .arg(segments.size())
                        .arg(project.segmentCount()));
    for (qsizetype s = 0; s < segments.size(); ++s) {
        const QString where = Tr::tr("segment %1").arg(s + 1);
        if (!segments.at(s).isObject())
            return fail(Tr::tr("%1: not an object").arg(where));
        const QJsonObject o = segments.at(s).toObject();
        const QJsonValue chosen = o.value(u"chosen"_qs);
        if (!chosen.isUndefined() && !chosen.isNull()) {
            ProjectResult result;
            if (!readResult(chosen, Tr::tr("%1, chosen result").arg(where), result))
                return false;
            project.setChosen(int(s), std::move(result));
        }
        const QJsonValue results = o.value(u"results"_qs);
        if (results.isUndefined())
            continue;
        if (!results.isArray())
            return fail(Tr::tr("%1: \"results\" is not a list").arg(where));
        const QJsonArray list = results.toArray();
        if (list.size() > ProjectFile::kMaxResults)
            return fail(Tr::tr("%1: %2 results (at most %3)")
                            .arg(where)
                            .arg(list.size())
                            .arg(ProjectFile::kMaxResults));
        std::vector<ProjectResult> kept(size_t(list.size()));
        for (qsizetype r = 0; r < list.size(); ++r)
            if (!readResult(list.at(r), Tr::tr("%1, result %2").arg(where).arg(r + 1),
                            kept[size_t(r)]))
                return false;
        project.setResults(int(s), std::move(kept));
    }
    return true;
}

// The character and the export options; both optional (projects before them have neither).
bool Reader::readDelivery(const QJsonObject &root)
{
    const QJsonValue character = root.value(u"character"_qs);
    if (!character.isUndefined()) {
        if (!character.isObject())
            return fail(Tr::tr("\"character\" is not an object"));
        const QJsonObject o = character.toObject();
        const QString where = Tr::tr("character");
        const std::optional<QString> file = readPath(o, u"file"_qs, where);
        const std::optional<QString> absoluteFile = readPath(o, u"absolute_file"_qs, where);
        const std::optional<QString> clip = readPath(o, u"database_clip"_qs, where);
        const std::optional<int> take = wholeNumber(o.value(u"take"_qs), 0);
        const std::optional<int> frame = wholeNumber(o.value(u"reference_frame"_qs), 0);
        if (!frame && !o.value(u"reference_frame"_qs).isUndefined())
            return fail(
                Tr::tr("character: the reference frame is not a whole number of at least 0"));
        if (!file || !absoluteFile || !clip)
            return false;
        if (!take && !o.value(u"take"_qs).isUndefined())
            return fail(Tr::tr("character: the take is not a whole number of at least 0"));
        ProjectCharacter c;
        if (!file->isEmpty() || !absoluteFile->isEmpty())
            c.file = resolve(*file, *absoluteFile, false);
        c.databaseClip = *clip;
        c.take = take.value_or(0);
        c.referenceFrame = frame.value_or(-1);
        m_opened.project.setCharacter(c);
    }
    const QJsonValue options = root.value(u"export"_qs);
    if (!options.isUndefined()) {
        if (!options.isObject())
            return fail(Tr::tr("\"export\" is not an object"));
        const Result<ExportOptions> read = ExportOptions::fromJson(options.toObject());
        if (!read)
            return fail(read.error());
        m_opened.project.setExportOptions(*read);
    }
    return true;
}

bool Reader::readUi(const QJsonValue &value)
{
    if (value.isUndefined())
        return true;
    if (!value.isObject())
        return fail(Tr::tr("\"ui\" is not an object"));
    const QJsonObject o = value.toObject();
    const QJsonValue segment = o.value(u"current_segment"_qs);
    if (!segment.isUndefined()) {
        const std::optional<int> n = wholeNumber(segment, 0);
        if (!n || *n >= m_opened.project.segmentCount())
            return fail(Tr::tr("ui: current segment %1 does not exist (the sketch has %2, numbered "
                               "from 0)")
                            .arg(segment.toVariant().toString())
                            .arg(m_opened.project.segmentCount()));
        m_opened.project.setCurrentSegment(*n);
    }
    const QJsonValue playhead = o.value(u"playhead_frame"_qs);
    if (!playhead.isUndefined()) {
        const std::optional<int> n = wholeNumber(playhead, 0);
        if (!n)
            return fail(Tr::tr("ui: the playhead frame is not a whole number of at least 0"));
        m_opened.project.setPlayheadFrame(*n);
    }
    return true;
}

Result<OpenedProject> Reader::run(const QJsonObject &root)
{
    using R = Result<OpenedProject>;
    if (root.value(u"format"_qs).toString() != kFormatTag)
        return R::failure(
            Tr::tr("not a MotionSketch project (no \"format\": \"%1\")").arg(kFormatTag));
    const QJsonValue version = root.value(u"version"_qs);
    if (wholeNumber(version, 0) != kVersion)
        return R::failure(Tr::tr("project version %1 is not one this program reads (it reads %2)")
                              .arg(version.toVariant().toString())
                              .arg(kVersion));

    // The sketch first: the segments are counted against it.
    const QJsonValue sketchValue = root.value(u"sketch"_qs);
    if (!sketchValue.isObject())
        return R::failure(Tr::tr("no \"sketch\" object"));
    // SketchFile validates the sketch as it validates a sketch file, from the same text.
    const Result<Sketch> sketch =
        SketchFile::parse(QJsonDocument(sketchValue.toObject()).toJson(QJsonDocument::Compact));
    if (!sketch)
        return R::failure(Tr::tr("sketch: %1").arg(sketch.error()));
    m_opened.project.setSketch(*sketch);

    if (!readDatabase(root.value(u"database"_qs)) || !readSegments(root.value(u"segments"_qs)) ||
        !readUi(root.value(u"ui"_qs)) || !readDelivery(root))
        return R::failure(m_error);

    const QJsonValue graph = root.value(u"graph"_qs);
    if (!graph.isUndefined()) {
        if (!graph.isObject())
            return R::failure(Tr::tr("\"graph\" is not an object"));
        Result<MotionGraph> read = GraphJson::read(graph.toObject(), m_loader);
        if (!read)
            return R::failure(read.error());
        m_opened.project.setGraph(std::move(*read));
    }
    m_opened.project.markSaved(m_projectPath);
    return std::move(m_opened);
}

QJsonObject resultToJson(const ProjectResult &r)
{
    QJsonArray matches;
    for (const auto &[query, frame] : r.matches)
        matches.append(QJsonArray{query, frame});
    return {{u"path"_qs, r.path},
            {u"take"_qs, r.take},
            {u"rank"_qs, r.rank},
            {u"cost"_qs, r.cost},
            {u"start_frame"_qs, r.startFrame},
            {u"end_frame"_qs, r.endFrame},
            {u"matches"_qs, matches}};
}

QByteArray compact(const QJsonObject &o)
{
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

// One member of the top-level object, indented as QJsonDocument indents.
void appendMember(QByteArray &out, const char *key, const QJsonValue &value)
{
    out.append(",\n    \"");
    out.append(key);
    out.append("\": ");
    QByteArray text = value.isArray() ? QJsonDocument(value.toArray()).toJson()
                                      : QJsonDocument(value.toObject()).toJson();
    text = text.trimmed();
    text.replace("\n", "\n    ");
    out.append(text);
}

} // namespace

Result<QJsonObject> ProjectFile::parseDocument(const QByteArray &json, qint64 maxBytes)
{
    using R = Result<QJsonObject>;
    if (json.size() > maxBytes)
        return R::failure(
            Tr::tr("%1 bytes: a project file holds at most %2").arg(json.size()).arg(maxBytes));
    if (json.trimmed().isEmpty())
        return R::failure(Tr::tr("the file is empty"));
    const Census census = takeCensus(json);
    if (census.values > kMaxValues || census.containers > kMaxContainers)
        return R::failure(Tr::tr("%1 values in %2 lists and objects: more than a project holds")
                              .arg(census.values)
                              .arg(census.containers));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError) {
        const qsizetype offset = std::clamp<qsizetype>(error.offset, 0, json.size());
        const qsizetype line = json.left(offset).count('\n') + 1;
        return R::failure(Tr::tr("not JSON: line %1 (offset %2): %3")
                              .arg(line)
                              .arg(offset)
                              .arg(error.errorString()));
    }
    if (!doc.isObject())
        return R::failure(Tr::tr("not a project file: the top level is not an object"));
    return doc.object();
}

Result<OpenedProject> ProjectFile::fromJson(const QJsonObject &root, const QString &projectPath,
                                            ClipLoader loader)
{
    return Reader(projectPath, std::move(loader)).run(root);
}

Result<OpenedProject> ProjectFile::parse(const QByteArray &json, const QString &projectPath,
                                         const QString &name, ClipLoader loader)
{
    Result<QJsonObject> root = parseDocument(json);
    Result<OpenedProject> opened = root ? fromJson(*root, projectPath, std::move(loader))
                                        : Result<OpenedProject>::failure(root.error());
    if (!opened && !name.isEmpty())
        return Result<OpenedProject>::failure(Tr::tr("%1: %2").arg(name, opened.error()));
    return opened;
}

Result<OpenedProject> ProjectFile::read(const QString &path, ClipLoader loader)
{
    using R = Result<OpenedProject>;
    const QFileInfo info(path);
    if (!info.exists())
        return R::failure(Tr::tr("%1: no such file").arg(path));
    if (info.isDir())
        return R::failure(Tr::tr("%1: a folder, not a project file").arg(path));
    if (info.size() > kMaxBytes)
        return R::failure(Tr::tr("%1: %2 MB: a project file holds at most %3 MB")
                              .arg(path)
                              .arg(QString::number(info.size() / 1048576.0, 'f', 1))
                              .arg(kMaxBytes / 1048576));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return R::failure(Tr::tr("%1: %2").arg(path, file.errorString()));
    // No more than the limit even if the file grew since it was measured.
    const QByteArray json = file.read(kMaxBytes + 1);
    return parse(json, info.absoluteFilePath(), info.fileName(), std::move(loader));
}

QByteArray ProjectFile::toJson(const Project &project, const QString &projectPath)
{
    QByteArray out = "{\n    \"format\": \"" + kFormatTag.toUtf8() +
                     "\",\n    \"version\": " + QByteArray::number(kVersion);
    if (!project.databaseFolder().isEmpty()) {
        QJsonObject database{{u"folder"_qs, storedPath(project.databaseFolder(), projectPath)},
                             {u"absolute_folder"_qs, project.databaseFolder()}};
        // Not compared with MotionDatabase::catalogPathFor(), which looks at the folder to find
        // out whether it can: the project holds a catalog only when one was chosen.
        if (!project.catalogPath().isEmpty()) {
            database.insert(u"catalog"_qs, storedPath(project.catalogPath(), projectPath));
            database.insert(u"absolute_catalog"_qs, project.catalogPath());
        }
        appendMember(out, "database", database);
    }
    appendMember(out, "ui",
                 QJsonObject{{u"current_segment"_qs, project.currentSegment()},
                             {u"playhead_frame"_qs, project.playheadFrame()}});
    // A line per result: a results list of QJsonDocument's indentation, a number per line, is
    // ten times as long and no easier to read.
    out.append(",\n    \"segments\": [");
    for (size_t s = 0; s < project.segments().size(); ++s) {
        const ProjectSegment &segment = project.segments()[s];
        out.append(s == 0 ? "\n        {" : ",\n        {");
        if (segment.chosen)
            out.append("\"chosen\": " + compact(resultToJson(*segment.chosen)));
        if (!segment.results.empty()) {
            out.append(segment.chosen ? ",\n         \"results\": [" : "\"results\": [");
            for (size_t r = 0; r < segment.results.size(); ++r) {
                out.append(r == 0 ? "\n            " : ",\n            ");
                out.append(compact(resultToJson(segment.results[r])));
            }
            out.append("]");
        }
        out.append("}");
    }
    out.append("]");
    appendMember(out, "graph", GraphJson::write(project.graph()));
    if (const ProjectCharacter &c = project.character(); !c.isEmpty()) {
        QJsonObject character{{u"take"_qs, c.take}};
        if (c.referenceFrame >= 0)
            character.insert(u"reference_frame"_qs, c.referenceFrame);
        if (!c.file.isEmpty()) {
            character.insert(u"file"_qs, storedPath(c.file, projectPath));
            character.insert(u"absolute_file"_qs, c.file);
        }
        if (!c.databaseClip.isEmpty())
            character.insert(u"database_clip"_qs, c.databaseClip);
        appendMember(out, "character", character);
    }
    if (!(project.exportOptions() == ExportOptions()))
        appendMember(out, "export", project.exportOptions().toJson());
    // SketchFile's own text: a line per stroke rather than a line per number.
    out.append(",\n    \"sketch\": ");
    out.append(SketchFile::toJson(project.sketch()).trimmed());
    out.append("\n}\n");
    return out;
}

Status ProjectFile::write(const Project &project, const QString &path)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Status::failure(Tr::tr("%1: %2").arg(path, file.errorString()));
    file.write(toJson(project, QFileInfo(path).absoluteFilePath()));
    if (!file.commit())
        return Status::failure(Tr::tr("%1: %2").arg(path, file.errorString()));
    return {};
}

} // namespace ms
