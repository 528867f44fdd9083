#include "io/FbxWriter.h"

#include "io/WholeFile.h"
#include "motion/EulerAngles.h"

#include <QByteArray>
#include <QDateTime>
#include <QtEndian>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

namespace ms {

namespace {

constexpr std::int64_t kTicksPerSecond = 46186158000; // FBX "KTime" units
constexpr std::uint32_t kFbxVersion = 7400;
constexpr int kSentinelSize = 13; // a null record: three zero uint32s and a zero name length

// Appends a value in the file's byte order (little endian), whatever the host's.
template <typename T> void put(QByteArray &out, T value)
{
    value = qToLittleEndian(value);
    out.append(reinterpret_cast<const char *>(&value), sizeof value);
}

// One node record. Properties are encoded as they are added, so that a node is only its name,
// its encoded property bytes and its children; offsets are resolved when the tree is written.
struct FbxNode
{
    explicit FbxNode(QByteArray nodeName) : name(std::move(nodeName)) {}

    QByteArray name;
    QByteArray props;
    std::uint32_t propCount = 0;
    // Writes "{ }" even without children: assimp rejects an object record without one, which
    // an AnimationLayer with no properties would otherwise be.
    bool scope = false;
    // Held by pointer so that a reference returned by child() survives adding its siblings.
    std::vector<std::unique_ptr<FbxNode>> children;

    FbxNode &child(const char *childName)
    {
        children.push_back(std::make_unique<FbxNode>(QByteArray(childName)));
        return *children.back();
    }

    FbxNode &i32(std::int32_t v) { return scalar('I', v); }
    FbxNode &i64(std::int64_t v) { return scalar('L', v); }
    FbxNode &f64(double v) { return scalar('D', v); }
    FbxNode &f32(float v) { return scalar('F', v); }
    FbxNode &boolean(bool v) { return scalar('C', static_cast<std::uint8_t>(v ? 1 : 0)); }
    FbxNode &str(QByteArrayView s) { return bytes('S', s); }
    FbxNode &raw(QByteArrayView s) { return bytes('R', s); }

    // Arrays are stored uncompressed (encoding 0): readers accept it and it keeps zlib out.
    template <typename T> FbxNode &array(char type, const std::vector<T> &values)
    {
        begin(type);
        put(props, static_cast<std::uint32_t>(values.size()));
        put(props, std::uint32_t{0});
        put(props, static_cast<std::uint32_t>(values.size() * sizeof(T)));
        for (T v : values)
            put(props, v);
        return *this;
    }

private:
    void begin(char type)
    {
        props.append(type);
        ++propCount;
    }
    template <typename T> FbxNode &scalar(char type, T v)
    {
        begin(type);
        put(props, v);
        return *this;
    }
    FbxNode &bytes(char type, QByteArrayView s)
    {
        begin(type);
        put(props, static_cast<std::uint32_t>(s.size()));
        props.append(s.data(), s.size());
        return *this;
    }
};

// Record layout of FBX 7.4: end offset (absolute in the file), property count and property
// bytes as uint32, then the name, the properties and, if there are children, the children
// closed by a null record. Nodes without properties get the null record too, as the FBX SDK
// writes them.
void writeNode(QByteArray &out, const FbxNode &node)
{
    const qsizetype start = out.size();
    put(out, std::uint32_t{0});
    put(out, node.propCount);
    put(out, static_cast<std::uint32_t>(node.props.size()));
    out.append(static_cast<char>(node.name.size()));
    out.append(node.name);
    out.append(node.props);
    if (!node.children.empty() || node.propCount == 0 || node.scope) {
        for (const auto &c : node.children)
            writeNode(out, *c);
        out.append(kSentinelSize, '\0');
    }
    qToLittleEndian(static_cast<std::uint32_t>(out.size()), out.data() + start);
}

// Binary FBX spells "Name::Class" as the name, 0x00 0x01, then the class.
QByteArray fbxName(const QByteArray &name, const char *cls)
{
    return name + QByteArray("\x00\x01", 2) + cls;
}

// One entry of a Properties70 block; the caller appends the values.
FbxNode &prop(FbxNode &p70, const char *name, const char *type, const char *label = "",
              const char *flags = "")
{
    return p70.child("P").str(name).str(type).str(label).str(flags);
}

std::int64_t ticksAt(int frame, double fps)
{
    return std::llround(frame * (static_cast<double>(kTicksPerSecond) / fps));
}

struct FrameRate
{
    double fps;
    int mode; // the FBX SDK's FbxTime::EMode
};

// Standard rates get their EMode so that importers show "30 fps" rather than a custom rate.
// A rate within 0.01% of a standard one is taken as that rate, keys included: BVH frame times
// are printed rounded (".0083333"), and a custom 120.0005 fps would leave Blender's keys off
// its integer frames. The standard rates themselves are at least 0.1% apart.
FrameRate fbxFrameRate(double fps)
{
    static const FrameRate standard[] = {
        {120.0, 1}, {100.0, 2},        {60.0, 3},         {50.0, 4},  {48.0, 5},
        {30.0, 6},  {30.0 / 1.001, 9}, {25.0, 10},        {24.0, 11}, {24.0 / 1.001, 13},
        {96.0, 15}, {72.0, 16},        {60.0 / 1.001, 17}};
    for (const FrameRate &rate : standard)
        if (std::abs(fps - rate.fps) < 1e-4 * rate.fps)
            return rate;
    return {fps, 14}; // eCustom, with CustomFrameRate
}

// FBX eEulerXYZ applies X first, i.e. R = Rz * Ry * Rx: the EulerOrder "ZYX" read left to
// right. Returns FBX's (x, y, z) and keeps previous in ZYX order for continuity.
const EulerOrder kFbxXyz{{2, 1, 0}};

Eigen::Vector3d fbxEulerDegrees(const Eigen::Quaterniond &q, Eigen::Vector3d *previousZyx)
{
    const Eigen::Vector3d zyx = eulerDegreesFromQuaternion(kFbxXyz, q, previousZyx);
    if (previousZyx)
        *previousZyx = zyx;
    return {zyx[2], zyx[1], zyx[0]};
}

// Bones are matched by name in every importer (assimp binds animation channels by node name),
// so duplicates such as several "End Site" joints get a numeric suffix.
std::vector<QByteArray> uniqueJointNames(const Skeleton &skeleton)
{
    std::vector<QByteArray> names;
    std::set<QByteArray> used;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        QByteArray base = skeleton.joint(j).name.toUtf8();
        if (base.isEmpty())
            base = "Joint" + QByteArray::number(j);
        QByteArray name = base;
        for (int n = 2; used.count(name); ++n)
            name = base + '_' + QByteArray::number(n);
        used.insert(name);
        names.push_back(name);
    }
    return names;
}

bool hasAnimatedRotation(const Motion &motion, int joint)
{
    const Eigen::Quaterniond &rest = motion.skeleton().joint(joint).restRotation;
    for (int f = 0; f < motion.frameCount(); ++f)
        if (motion.rotation(f, joint).angularDistance(rest) > 1e-9)
            return true;
    return false;
}

void addHeaderExtension(FbxNode &root)
{
    FbxNode &header = root.child("FBXHeaderExtension");
    header.child("FBXHeaderVersion").i32(1003);
    header.child("FBXVersion").i32(static_cast<std::int32_t>(kFbxVersion));
    header.child("EncryptionType").i32(0);
    const QDateTime now = QDateTime::currentDateTime();
    FbxNode &stamp = header.child("CreationTimeStamp");
    stamp.child("Version").i32(1000);
    stamp.child("Year").i32(now.date().year());
    stamp.child("Month").i32(now.date().month());
    stamp.child("Day").i32(now.date().day());
    stamp.child("Hour").i32(now.time().hour());
    stamp.child("Minute").i32(now.time().minute());
    stamp.child("Second").i32(now.time().second());
    stamp.child("Millisecond").i32(now.time().msec());
    header.child("Creator").str("MotionSketch");

    // Reportedly required by the FBX SDK for a valid file; the contents do not matter.
    FbxNode &info =
        header.child("SceneInfo").str(fbxName("GlobalInfo", "SceneInfo")).str("UserData");
    info.child("Type").str("UserData");
    info.child("Version").i32(100);
    FbxNode &meta = info.child("MetaData");
    meta.child("Version").i32(100);
    for (const char *field : {"Title", "Subject", "Author", "Keywords", "Revision", "Comment"})
        meta.child(field).str("");
    FbxNode &p70 = info.child("Properties70");
    prop(p70, "Original", "Compound");
    prop(p70, "Original|ApplicationVendor", "KString").str("MotionSketch");
    prop(p70, "Original|ApplicationName", "KString").str("MotionSketch");
    prop(p70, "LastSaved", "Compound");
    prop(p70, "LastSaved|ApplicationVendor", "KString").str("MotionSketch");
    prop(p70, "LastSaved|ApplicationName", "KString").str("MotionSketch");

    // The FBX SDK ties FileId, CreationTime and the footer code together. These fixed values are
    // a set taken from real files (Blender's exporter writes the same), hence no real date here.
    root.child("FileId").raw(QByteArrayView("\x28\xb3\x2a\xeb\xb6\x24\xcc\xc2"
                                            "\xbf\xc8\xb0\x2a\xa9\x2b\xfc\xf1",
                                            16));
    root.child("CreationTime").str("1970-01-01 10:00:00:000");
    root.child("Creator").str("MotionSketch");
}

void addGlobalSettings(FbxNode &root, FrameRate rate, std::int64_t stop, const FbxSpace &space)
{
    FbxNode &settings = root.child("GlobalSettings");
    settings.child("Version").i32(1000);
    FbxNode &p70 = settings.child("Properties70");
    // Y up, Z front, X to the side: the right-handed frame BVH and most mocap data use; or Z up
    // with the front at -Y, the same frame turned (toZUp).
    const int up = space.zUp ? 2 : 1;
    prop(p70, "UpAxis", "int", "Integer").i32(up);
    prop(p70, "UpAxisSign", "int", "Integer").i32(1);
    prop(p70, "FrontAxis", "int", "Integer").i32(space.zUp ? 1 : 2);
    prop(p70, "FrontAxisSign", "int", "Integer").i32(space.zUp ? -1 : 1);
    prop(p70, "CoordAxis", "int", "Integer").i32(0);
    prop(p70, "CoordAxisSign", "int", "Integer").i32(1);
    prop(p70, "OriginalUpAxis", "int", "Integer").i32(up);
    prop(p70, "OriginalUpAxisSign", "int", "Integer").i32(1);
    prop(p70, "UnitScaleFactor", "double", "Number").f64(space.centimetersPerUnit);
    prop(p70, "OriginalUnitScaleFactor", "double", "Number").f64(space.centimetersPerUnit);
    prop(p70, "AmbientColor", "ColorRGB", "Color").f64(0).f64(0).f64(0);
    prop(p70, "DefaultCamera", "KString").str("Producer Perspective");
    prop(p70, "TimeMode", "enum").i32(rate.mode);
    prop(p70, "TimeSpanStart", "KTime", "Time").i64(0);
    prop(p70, "TimeSpanStop", "KTime", "Time").i64(stop);
    prop(p70, "CustomFrameRate", "double", "Number").f64(rate.fps);
}

struct Connections
{
    FbxNode &node;
    void oo(std::int64_t child, std::int64_t parent)
    {
        node.child("C").str("OO").i64(child).i64(parent);
    }
    void op(std::int64_t child, std::int64_t parent, const char *property)
    {
        node.child("C").str("OP").i64(child).i64(parent).str(property);
    }
};

void addCurve(FbxNode &objects, std::int64_t id, const std::vector<std::int64_t> &times,
              const std::vector<float> &values)
{
    FbxNode &curve = objects.child("AnimationCurve").i64(id).str(fbxName("", "AnimCurve")).str("");
    curve.child("Default").f64(values.front());
    curve.child("KeyVer").i32(4008);
    curve.child("KeyTime").array('l', times);
    curve.child("KeyValueFloat").array('f', values);
    // One attribute block shared by all keys (its reference count is the key count): linear
    // interpolation plus the tangent bits and weights real exporters write with it.
    curve.child("KeyAttrFlags")
        .array('i', std::vector<std::int32_t>{(1 << 2) | (1 << 8) | (1 << 13) | (1 << 14)});
    curve.child("KeyAttrDataFloat")
        .array('f', std::vector<float>{0.0f, 0.0f, 9.419963346924634e-30f, 0.0f});
    curve.child("KeyAttrRefCount")
        .array('i', std::vector<std::int32_t>{static_cast<std::int32_t>(times.size())});
}

// The motion with its roots turned a quarter about X: Y up, +Z front becomes Z up, -Y front.
Motion toZUp(const Motion &motion)
{
    Motion out = motion;
    const Eigen::Quaterniond turn(
        Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
    Skeleton &skeleton = out.skeleton();
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        if (skeleton.joint(j).parent >= 0)
            continue;
        skeleton.joint(j).offset = turn * skeleton.joint(j).offset;
        skeleton.joint(j).restRotation = turn * skeleton.joint(j).restRotation;
        for (int f = 0; f < out.frameCount(); ++f) {
            out.translation(f, j) = turn * out.translation(f, j);
            out.rotation(f, j) = turn * out.rotation(f, j);
        }
    }
    return out;
}

// Builds the whole document; returns it serialized with header and footer.
QByteArray encodeFbx(const Motion &motion, const FbxSpace &space)
{
    const Skeleton &skeleton = motion.skeleton();
    const int jointCount = skeleton.jointCount();
    const int frames = motion.frameCount();
    const FrameRate rate = fbxFrameRate(motion.fps());
    const double fps = rate.fps;
    const std::int64_t stop = frames > 0 ? ticksAt(frames - 1, fps) : 0;
    const QByteArray take =
        motion.name().isEmpty() ? QByteArray("Take 001") : motion.name().toUtf8();
    const std::vector<QByteArray> names = uniqueJointNames(skeleton);

    std::int64_t nextId = 1000000;
    auto newId = [&nextId] { return nextId++; };

    FbxNode root{QByteArray()};
    addHeaderExtension(root);
    addGlobalSettings(root, rate, stop, space);

    FbxNode &documents = root.child("Documents");
    documents.child("Count").i32(1);
    FbxNode &document = documents.child("Document").i64(newId()).str("Scene").str("Scene");
    FbxNode &docProps = document.child("Properties70");
    prop(docProps, "SourceObject", "object");
    prop(docProps, "ActiveAnimStackName", "KString").str(take);
    document.child("RootNode").i64(0);

    root.child("References");
    FbxNode &definitions = root.child("Definitions");
    FbxNode &objects = root.child("Objects");
    Connections connections{root.child("Connections")};

    std::vector<std::int64_t> modelIds(jointCount);
    for (int j = 0; j < jointCount; ++j) {
        const Joint &joint = skeleton.joint(j);
        modelIds[j] = newId();
        const std::int64_t attributeId = newId();

        FbxNode &attribute = objects.child("NodeAttribute")
                                 .i64(attributeId)
                                 .str(fbxName(names[j], "NodeAttribute"))
                                 .str("LimbNode");
        attribute.child("TypeFlags").str("Skeleton");

        FbxNode &model =
            objects.child("Model").i64(modelIds[j]).str(fbxName(names[j], "Model")).str("LimbNode");
        model.child("Version").i32(232);
        FbxNode &p70 = model.child("Properties70");
        // RotationOrder is ignored by the SDK (and Blender) unless RotationActive is set.
        prop(p70, "RotationActive", "bool").i32(1);
        prop(p70, "RotationOrder", "enum").i32(0); // eEulerXYZ
        prop(p70, "InheritType", "enum").i32(1);   // eInheritRSrs, as Maya and Blender write
        prop(p70, "DefaultAttributeIndex", "int", "Integer").i32(0);
        const Eigen::Vector3d &t = joint.offset;
        const Eigen::Vector3d r = fbxEulerDegrees(joint.restRotation, nullptr);
        prop(p70, "Lcl Translation", "Lcl Translation", "", "A").f64(t.x()).f64(t.y()).f64(t.z());
        prop(p70, "Lcl Rotation", "Lcl Rotation", "", "A").f64(r.x()).f64(r.y()).f64(r.z());
        prop(p70, "Lcl Scaling", "Lcl Scaling", "", "A").f64(1).f64(1).f64(1);
        model.child("MultiLayer").i32(0);
        model.child("MultiTake").i32(0);
        model.child("Shading").boolean(true);
        model.child("Culling").str("CullingOff");

        connections.oo(modelIds[j], joint.parent >= 0 ? modelIds[joint.parent] : 0);
        connections.oo(attributeId, modelIds[j]);
    }

    int curveNodeCount = 0;
    if (frames > 0) {
        const std::int64_t stackId = newId();
        const std::int64_t layerId = newId();
        FbxNode &stack =
            objects.child("AnimationStack").i64(stackId).str(fbxName(take, "AnimStack")).str("");
        FbxNode &stackProps = stack.child("Properties70");
        prop(stackProps, "LocalStart", "KTime", "Time").i64(0);
        prop(stackProps, "LocalStop", "KTime", "Time").i64(stop);
        prop(stackProps, "ReferenceStart", "KTime", "Time").i64(0);
        prop(stackProps, "ReferenceStop", "KTime", "Time").i64(stop);
        // Same name as the stack, so Blender names the action "<armature>|<take>".
        FbxNode &layer =
            objects.child("AnimationLayer").i64(layerId).str(fbxName(take, "AnimLayer")).str("");
        layer.scope = true;
        connections.oo(layerId, stackId);

        std::vector<std::int64_t> times(frames);
        for (int f = 0; f < frames; ++f)
            times[f] = ticksAt(f, fps);

        // channels[f] holds one frame's (x, y, z); becomes a T or R curve node with three curves.
        auto addCurveNode = [&](int joint, const char *nodeName, const char *property,
                                const std::vector<Eigen::Vector3d> &channels) {
            const std::int64_t nodeId = newId();
            FbxNode &node = objects.child("AnimationCurveNode")
                                .i64(nodeId)
                                .str(fbxName(nodeName, "AnimCurveNode"))
                                .str("");
            FbxNode &p70 = node.child("Properties70");
            static const char *const axes[3] = {"d|X", "d|Y", "d|Z"};
            for (int a = 0; a < 3; ++a) {
                prop(p70, axes[a], "Number", "", "A").f64(channels.front()[a]);
                std::vector<float> values(frames);
                for (int f = 0; f < frames; ++f)
                    values[f] = static_cast<float>(channels[f][a]);
                const std::int64_t curveId = newId();
                addCurve(objects, curveId, times, values);
                connections.op(curveId, nodeId, axes[a]);
            }
            connections.oo(nodeId, layerId);
            connections.op(nodeId, modelIds[joint], property);
            ++curveNodeCount;
        };

        std::vector<Eigen::Vector3d> channels(frames);
        for (int j = 0; j < jointCount; ++j) {
            const Joint &joint = skeleton.joint(j);
            if (joint.parent < 0 || motion.hasAnimatedTranslation(j)) {
                for (int f = 0; f < frames; ++f)
                    channels[f] = motion.translation(f, j);
                addCurveNode(j, "T", "Lcl Translation", channels);
            }
            if (!joint.endSite || hasAnimatedRotation(motion, j)) {
                // Start from the rest pose's angles so the curve continues from the bind pose.
                Eigen::Vector3d previous = eulerDegreesFromQuaternion(kFbxXyz, joint.restRotation);
                for (int f = 0; f < frames; ++f)
                    channels[f] = fbxEulerDegrees(motion.rotation(f, j), &previous);
                addCurveNode(j, "R", "Lcl Rotation", channels);
            }
        }
    }

    // Object counts by type: the SDK sizes its tables from them; assimp and Blender ignore them.
    const bool animated = frames > 0;
    const std::pair<const char *, int> types[] = {{"GlobalSettings", 1},
                                                  {"Model", jointCount},
                                                  {"NodeAttribute", jointCount},
                                                  {"AnimationStack", animated ? 1 : 0},
                                                  {"AnimationLayer", animated ? 1 : 0},
                                                  {"AnimationCurveNode", curveNodeCount},
                                                  {"AnimationCurve", 3 * curveNodeCount}};
    int total = 0;
    for (const auto &type : types)
        total += type.second;
    definitions.child("Version").i32(100);
    definitions.child("Count").i32(total);
    for (const auto &[type, count] : types)
        if (count > 0)
            definitions.child("ObjectType").str(type).child("Count").i32(count);

    FbxNode &takes = root.child("Takes");
    takes.child("Current").str(animated ? take : QByteArray());
    if (animated) {
        FbxNode &takeNode = takes.child("Take").str(take);
        takeNode.child("FileName").str(take + ".tak");
        takeNode.child("LocalTime").i64(0).i64(stop);
        takeNode.child("ReferenceTime").i64(0).i64(stop);
    }

    QByteArray out("Kaydara FBX Binary  \0\x1a\0", 23);
    put(out, kFbxVersion);
    for (const auto &node : root.children)
        writeNode(out, *node);
    out.append(kSentinelSize, '\0');

    // Footer, byte for byte as the FBX SDK and Blender write it: a footer code, four zero bytes,
    // zero padding to a 16-byte boundary (a full 16 if already aligned), the version, 120 zeros
    // and a closing magic.
    out.append("\xfa\xbc\xab\x09\xd0\xc8\xd4\x66\xb1\x76\xfb\x83\x1c\xf7\x26\x7e", 16);
    out.append(4, '\0');
    const qsizetype pad = 16 - out.size() % 16;
    out.append(pad, '\0');
    put(out, kFbxVersion);
    out.append(120, '\0');
    out.append("\xf8\x5a\x8c\x6a\xde\xf5\xd9\x7e\xec\xe9\x0c\xe3\x75\x8f\x29\x0b", 16);
    return out;
}

} // namespace

Status writeFbx(const Motion &motion, const QString &path, const FbxSpace &space)
{
    if (motion.jointCount() == 0)
        return Status::failure(
            QStringLiteral("Cannot write %1: the motion has no joints.").arg(path));
    if (motion.fps() <= 0)
        return Status::failure(
            QStringLiteral("Cannot write %1: the frame rate is not positive.").arg(path));

    if (!(space.centimetersPerUnit > 0) || !std::isfinite(space.centimetersPerUnit))
        return Status::failure(
            QStringLiteral("Cannot write %1: the unit scale is not positive.").arg(path));
    const QByteArray data = encodeFbx(space.zUp ? toZUp(motion) : motion, space);
    // FBX 7.4 records hold 32-bit file offsets.
    if (data.size() > std::numeric_limits<std::uint32_t>::max())
        return Status::failure(
            QStringLiteral("Cannot write %1: the motion is too long for FBX 7.4 (over 4 GB).")
                .arg(path));

    return writeWholeFile(path, data);
}

} // namespace ms
