#include "io/AsfAmcReader.h"

#include "motion/EulerAngles.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ms {

namespace {

// Hard limits so that a hostile file cannot make us allocate gigabytes: lines are read into a
// fixed buffer, and a Motion costs about 56 bytes per joint and frame.
constexpr qint64 kMaxLineLength = 64 * 1024;
constexpr int kMaxBones = 1000;
constexpr qint64 kMaxFrameJoints = 10'000'000;

using Tokens = std::vector<std::string_view>;

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(AsfAmcReader)
};

QString shown(std::string_view s)
{
    return u'"' + QString::fromUtf8(s.data(), qsizetype(std::min<size_t>(s.size(), 40))) + u'"';
}

char lower(char c)
{
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

// Acclaim keywords and bone names are case-insensitive (VICON writes "RX", CMU "rx").
bool same(std::string_view a, std::string_view b)
{
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](char x, char y) { return lower(x) == lower(y); });
}

bool number(std::string_view s, double &out, bool allowInfinite = false)
{
    if (s.size() > 1 && s.front() == '+')
        s.remove_prefix(1);
    const char *end = s.data() + s.size();
    const auto [ptr, ec] = std::from_chars(s.data(), end, out);
    if (ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range))
        return false;
    // Out of range is an underflow such as "1e-400", which strtod rounds to zero, or an overflow,
    // which it makes infinite.
    if (ec == std::errc::result_out_of_range)
        out = std::strtod(std::string(s).c_str(), nullptr);
    return std::isfinite(out) || (allowInfinite && std::isinf(out));
}

// The channels of the root "order" and of a bone "dof"; an axis is the value modulo 3, and
// Stretch ("l") lengthens the bone. No fixed underlying type: lupdate loses track of the
// classes after an unscoped enum that has one, and files their strings under wrong contexts.
enum Dof { RX, RY, RZ, TX, TY, TZ, Stretch };

int parseDof(std::string_view s)
{
    static constexpr std::string_view names[] = {"rx", "ry", "rz", "tx", "ty", "tz", "l"};
    const auto it = std::find_if(std::begin(names), std::end(names),
                                 [s](std::string_view n) { return same(s, n); });
    return it == std::end(names) ? -1 : int(it - std::begin(names));
}

bool parseOrder(std::string_view s, EulerOrder &order)
{
    return EulerOrder::parse(QString::fromLatin1(s.data(), qsizetype(s.size())), order);
}

Eigen::Quaterniond axisRotation(int axis, double radians)
{
    return Eigen::Quaterniond(Eigen::AngleAxisd(radians, Eigen::Vector3d::Unit(axis)));
}

// Acclaim orders name fixed axes in the order they are applied: "XYZ" is Rz * Ry * Rx, the
// reverse of EulerOrder's convention.
Eigen::Quaterniond fixedAxes(const EulerOrder &order, const Eigen::Vector3d &radians)
{
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (int axis : order.axes)
        q = axisRotation(axis, radians[axis]) * q;
    return q;
}

// One frame's values of a dof list: M as the product of its rotations, the first listed applied
// first like the root's fixed-axis "order", plus the translation and the stretch.
void applyDofs(const std::vector<int> &dofs, const double *v, Eigen::Quaterniond &m,
               Eigen::Vector3d &t, double &stretch)
{
    m.setIdentity();
    t.setZero();
    stretch = 0.0;
    for (size_t i = 0; i < dofs.size(); ++i) {
        if (dofs[i] <= RZ)
            m = axisRotation(dofs[i], v[i]) * m;
        else if (dofs[i] <= TZ)
            t[dofs[i] - TX] = v[i];
        else
            stretch = v[i];
    }
}

// Reads a file a line at a time into a fixed buffer, so that memory stays bounded whatever the
// file, and splits lines into tokens: commas and parentheses are whitespace in Acclaim files.
class LineReader
{
public:
    explicit LineReader(const QString &path)
        : m_file(path), m_name(QFileInfo(path).fileName()), m_buffer(kMaxLineLength + 1)
    {
    }

    bool open()
    {
        if (!m_file.open(QIODevice::ReadOnly))
            m_error = Tr::tr("%1: %2").arg(m_name, m_file.errorString());
        return m_error.isEmpty();
    }

    // False at the end of the file or on an error; then error() tells which.
    bool next()
    {
        m_tokens.clear();
        const qint64 n = m_file.readLine(m_buffer.data(), kMaxLineLength + 1);
        if (n <= 0)
            return n < 0 && !m_file.atEnd() ? fail(m_file.errorString()) : false;
        ++m_line;
        if (m_buffer[n - 1] != '\n' && !m_file.atEnd())
            return fail(Tr::tr("line longer than %1 bytes").arg(kMaxLineLength));
        const char *p = m_buffer.data();
        auto separator = [](char c) {
            return static_cast<unsigned char>(c) <= ' ' || c == ',' || c == '(' || c == ')';
        };
        for (qint64 i = 0; i < n && p[i] != '#';) {
            const qint64 start = i;
            while (i < n && !separator(p[i]) && p[i] != '#')
                ++i;
            if (i > start)
                m_tokens.emplace_back(p + start, size_t(i - start));
            else
                ++i;
        }
        return true;
    }

    const Tokens &tokens() const { return m_tokens; }
    const QString &error() const { return m_error; }
    int line() const { return m_line; }

    bool fail(const QString &message, int line = -1)
    {
        line = line < 0 ? m_line : line;
        m_error = line == 0 ? Tr::tr("%1: %2").arg(m_name, message)
                            : Tr::tr("%1, line %2: %3").arg(m_name).arg(line).arg(message);
        return false;
    }

private:
    QFile m_file;
    QString m_name;
    std::vector<char> m_buffer;
    Tokens m_tokens;
    QString m_error;
    int m_line = 0;
};

struct Bone
{
    std::string name;
    int line = 0;
    Eigen::Vector3d direction = Eigen::Vector3d::Constant(std::nan("")); // NaN: not given
    double length = -1.0;                                                // negative: not given
    Eigen::Vector3d axisAngles = Eigen::Vector3d::Zero();
    EulerOrder axisOrder = {{0, 1, 2}};
    Eigen::Quaterniond axis = Eigen::Quaterniond::Identity(); // Acclaim's C
    std::vector<int> dofs;
    size_t limits = 0; // checked against the dofs; forward kinematics ignores them
    int parent = -2;   // -2: not in the hierarchy, -1: the root
    int parentLine = 0;
    std::vector<int> children;
    int joint = -1;
    int endJoint = -1;
    int firstValue = 0; // index of its first dof in an AMC frame
};

// The parsed skeleton file, and the Skeleton made from it.
class Asf
{
public:
    bool degrees = true;
    // Acclaim lengths are inches divided by this (CMU's files say 0.45).
    double lengthUnit = 1.0;
    std::vector<int> rootOrder = {TX, TY, TZ, RX, RY, RZ};
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    std::vector<Bone> bones;
    std::vector<int> order; // bones, parents first
    int valuesPerFrame = 0;
    Skeleton skeleton;

    int find(std::string_view name, std::string &key) const
    {
        key.resize(name.size());
        std::transform(name.begin(), name.end(), key.begin(), lower);
        const auto it = m_index.find(key);
        return it == m_index.end() ? -1 : it->second;
    }

    bool parse(LineReader &in)
    {
        m_in = &in;
        while (in.next()) {
            const Tokens &t = in.tokens();
            if (t.empty())
                continue;
            if (t[0].front() == ':') {
                if (m_bone >= 0)
                    return in.fail(Tr::tr("bone definition without \"end\""));
                m_section = same(t[0], ":units")       ? Section::Units
                            : same(t[0], ":root")      ? Section::Root
                            : same(t[0], ":bonedata")  ? Section::BoneData
                            : same(t[0], ":hierarchy") ? Section::Hierarchy
                                                       : Section::Other; // :documentation...
            } else if (!(m_section == Section::Units       ? units(t)
                         : m_section == Section::Root      ? root(t)
                         : m_section == Section::BoneData  ? bone(t)
                         : m_section == Section::Hierarchy ? hierarchy(t)
                                                           : true)) {
                return false;
            }
        }
        if (m_bone >= 0 && in.error().isEmpty())
            in.fail(Tr::tr("the file ends inside a bone definition"));
        return in.error().isEmpty() && finish();
    }

private:
    enum class Section { Other, Units, Root, BoneData, Hierarchy };

    bool vector(const Tokens &t, Eigen::Vector3d &v)
    {
        if (t.size() < 4)
            return m_in->fail(Tr::tr("%1 needs three numbers").arg(shown(t[0])));
        for (int i = 0; i < 3; ++i)
            if (!number(t[1 + i], v[i]))
                return m_in->fail(Tr::tr("%1 is not a number").arg(shown(t[1 + i])));
        return true;
    }

    bool dofList(const Tokens &t, std::vector<int> &dofs, bool isRoot)
    {
        dofs.clear();
        for (size_t i = 1; i < t.size(); ++i) {
            const int dof = parseDof(t[i]);
            if (dof < 0 || (isRoot && dof == Stretch) || std::ranges::count(dofs, dof))
                return m_in->fail(Tr::tr("bad channel %1").arg(shown(t[i])));
            dofs.push_back(dof);
        }
        return true;
    }

    bool units(const Tokens &t)
    {
        double value = 0.0;
        if (t.size() != 2)
            return m_in->fail(Tr::tr("%1 needs one value").arg(shown(t[0])));
        if (same(t[0], "angle") && !same(t[1], "deg") && !same(t[1], "rad"))
            return m_in->fail(Tr::tr("unknown angle unit %1").arg(shown(t[1])));
        if (same(t[0], "angle"))
            degrees = same(t[1], "deg");
        else if (!number(t[1], value) || value <= 0) // mass is only validated
            return m_in->fail(Tr::tr("%1 is not a usable unit").arg(shown(t[1])));
        else if (same(t[0], "length"))
            lengthUnit = value;
        return true;
    }

    bool root(const Tokens &t)
    {
        if (same(t[0], "order"))
            return dofList(t, rootOrder, true);
        if (same(t[0], "axis") && (t.size() != 2 || !parseOrder(t[1], m_rootAxis)))
            return m_in->fail(Tr::tr("bad root axis order"));
        if (same(t[0], "position") || same(t[0], "orientation"))
            return vector(t, same(t[0], "position") ? position : m_orientationAngles);
        return true;
    }

    bool bone(const Tokens &t)
    {
        if (same(t[0], "begin")) {
            if (m_bone >= 0 || bones.size() >= size_t(kMaxBones))
                return m_in->fail(
                    Tr::tr("\"begin\" inside a bone, or over %1 bones").arg(kMaxBones));
            m_bone = int(bones.size());
            bones.emplace_back().line = m_in->line();
            return true;
        }
        if (m_bone < 0)
            return m_in->fail(Tr::tr("%1 outside begin/end").arg(shown(t[0])));
        Bone &b = bones[m_bone];
        double value = 0.0;
        // Limits continue on the following lines, one (min max) pair per dof.
        m_inLimits = same(t[0], "limits") || (m_inLimits && number(t[0], value, true));
        if (m_inLimits) {
            const size_t first = same(t[0], "limits") ? 1 : 0;
            for (size_t i = first; i < t.size(); ++i)
                if (!number(t[i], value, true) || (t.size() - first) % 2 != 0)
                    return m_in->fail(Tr::tr("limits must be (min max) pairs of numbers"));
            b.limits += (t.size() - first) / 2;
            if (b.limits > b.dofs.size())
                return m_in->fail(Tr::tr("more limits than dofs"));
        } else if (same(t[0], "end")) {
            if (b.name.empty() || b.direction.hasNaN() || b.length < 0)
                return m_in->fail(Tr::tr("bone without name, direction or length"));
            if (b.limits != 0 && b.limits != b.dofs.size())
                return m_in->fail(Tr::tr("%1 limits for %2 dofs").arg(b.limits).arg(b.dofs.size()));
            m_bone = -1;
        } else if (same(t[0], "name")) {
            if (t.size() != 2 || !b.name.empty() || same(t[1], "root") || find(t[1], m_key) >= 0)
                return m_in->fail(Tr::tr("missing or repeated bone name"));
            b.name = std::string(t[1]);
            m_index.emplace(m_key, m_bone);
        } else if (same(t[0], "direction")) {
            return vector(t, b.direction);
        } else if (same(t[0], "length")) {
            if (t.size() != 2 || !number(t[1], b.length) || b.length < 0)
                return m_in->fail(Tr::tr("bad bone length"));
        } else if (same(t[0], "axis")) {
            if (!vector(t, b.axisAngles))
                return false;
            if (t.size() > 5 || (t.size() == 5 && !parseOrder(t[4], b.axisOrder)))
                return m_in->fail(Tr::tr("bad axis order"));
        } else if (same(t[0], "dof")) {
            return dofList(t, b.dofs, false);
        } // id, bodymass, cofmass and vendor keys do not affect the motion
        return true;
    }

    bool hierarchy(const Tokens &t)
    {
        if (same(t[0], "begin") || same(t[0], "end"))
            return true;
        const bool isRoot = same(t[0], "root");
        const int parent = isRoot ? -1 : find(t[0], m_key);
        if (!isRoot && parent < 0)
            return m_in->fail(Tr::tr("unknown bone %1").arg(shown(t[0])));
        for (size_t i = 1; i < t.size(); ++i) {
            const int child = find(t[i], m_key);
            if (child < 0)
                return m_in->fail(Tr::tr("unknown bone %1").arg(shown(t[i])));
            if (bones[child].parent != -2 || child == parent)
                return m_in->fail(Tr::tr("bone %1 has two parents").arg(shown(t[i])));
            bones[child].parent = parent;
            bones[child].parentLine = m_in->line();
            (isRoot ? m_rootChildren : bones[parent].children).push_back(child);
        }
        return true;
    }

    bool finish()
    {
        const double toRadians = degrees ? std::numbers::pi / 180.0 : 1.0;
        orientation = fixedAxes(m_rootAxis, m_orientationAngles * toRadians);
        valuesPerFrame = int(rootOrder.size());
        for (Bone &b : bones) {
            if (b.parent == -2)
                return m_in->fail(Tr::tr("bone %1 is not in the hierarchy").arg(shown(b.name)),
                                  b.line);
            // The spec calls direction a unit vector; six-digit exports are slightly off.
            const double norm = b.direction.norm();
            if (norm < 1e-12 && b.length > 0)
                return m_in->fail(Tr::tr("bone %1 has no direction").arg(shown(b.name)), b.line);
            b.direction =
                norm < 1e-12 ? Eigen::Vector3d::Zero().eval() : (b.direction / norm).eval();
            b.axis = fixedAxes(b.axisOrder, b.axisAngles * toRadians);
            b.firstValue = valuesPerFrame;
            valuesPerFrame += int(b.dofs.size());
        }
        Joint rootJoint;
        rootJoint.name = QStringLiteral("root");
        rootJoint.offset = position;
        rootJoint.restRotation = orientation;
        skeleton.addJoint(rootJoint);
        skeleton.setMetersPerUnit(0.0254 / lengthUnit);
        // Depth first, so that a limb's joints are adjacent as in BVH.
        std::vector<int> stack(m_rootChildren.rbegin(), m_rootChildren.rend());
        while (!stack.empty()) {
            Bone &b = bones[stack.back()];
            order.push_back(stack.back());
            stack.pop_back();
            stack.insert(stack.end(), b.children.rbegin(), b.children.rend());
            Joint joint;
            joint.name = QString::fromStdString(b.name);
            joint.parent = b.parent < 0 ? 0 : bones[b.parent].joint;
            // At rest every bone frame is the world frame, so the parent's tip vector is
            // already in the parent joint's frame.
            if (b.parent >= 0)
                joint.offset = bones[b.parent].direction * bones[b.parent].length;
            b.joint = skeleton.addJoint(joint);
            if (b.children.empty()) {
                Joint end;
                end.name = joint.name + QStringLiteral("_end");
                end.parent = b.joint;
                end.offset = b.direction * b.length;
                end.endSite = true;
                b.endJoint = skeleton.addJoint(end);
            }
        }
        for (const Bone &b : bones) // every bone has one parent: the unreached form cycles
            if (b.joint < 0)
                return m_in->fail(Tr::tr("bone %1 is in a cycle").arg(shown(b.name)), b.parentLine);
        return true;
    }

    LineReader *m_in = nullptr;
    Section m_section = Section::Other;
    int m_bone = -1; // inside begin/end of :bonedata
    bool m_inLimits = false;
    std::string m_key;
    std::unordered_map<std::string, int> m_index; // lower-case name -> bone
    std::vector<int> m_rootChildren;
    EulerOrder m_rootAxis = {{0, 1, 2}};
    Eigen::Vector3d m_orientationAngles = Eigen::Vector3d::Zero();
};

// Fills values with each frame's dofs in ASF order (zero, the rest pose, for bones a frame
// leaves out), angles in radians.
bool parseAmc(LineReader &in, const Asf &asf, std::vector<double> &values, int &frames)
{
    const int joints = asf.skeleton.jointCount();
    const int perFrame = asf.valuesPerFrame;
    const int rootSlot = int(asf.bones.size());
    std::vector<int> seenInFrame(asf.bones.size() + 1, -1);
    int bonesInFrame = 0;
    int fewestBones = INT_MAX;
    double toRadians = asf.degrees ? std::numbers::pi / 180.0 : 1.0;
    std::string key;
    frames = 0;
    while (in.next()) {
        const Tokens &t = in.tokens();
        if (t.empty())
            continue;
        long long frameNumber = 0;
        const char *end = t[0].data() + t[0].size();
        if (t[0].front() == ':') { // also :FULLY-SPECIFIED and vendor keywords
            if (same(t[0], ":DEGREES") || same(t[0], ":RADIANS"))
                toRadians = same(t[0], ":DEGREES") ? std::numbers::pi / 180.0 : 1.0;
        } else if (t.size() == 1 && std::from_chars(t[0].data(), end, frameNumber).ptr == end) {
            if (qint64(frames + 1) * std::max(joints, perFrame) > kMaxFrameJoints)
                return in.fail(Tr::tr("more than %1 joint-frames").arg(kMaxFrameJoints));
            if (frames > 0)
                fewestBones = std::min(fewestBones, bonesInFrame);
            values.resize(values.size() + size_t(perFrame), 0.0);
            ++frames;
            bonesInFrame = 0;
        } else {
            const int slot = same(t[0], "root") ? rootSlot : asf.find(t[0], key);
            if (slot < 0)
                return in.fail(Tr::tr("unknown bone %1").arg(shown(t[0])));
            if (frames == 0)
                return in.fail(Tr::tr("bone values before the first frame number"));
            const std::vector<int> &dofs = slot == rootSlot ? asf.rootOrder : asf.bones[slot].dofs;
            if (t.size() - 1 != dofs.size())
                return in.fail(Tr::tr("%1 has %2 values, expected %3")
                                   .arg(shown(t[0]))
                                   .arg(t.size() - 1)
                                   .arg(dofs.size()));
            if (seenInFrame[slot] == frames)
                return in.fail(Tr::tr("%1 appears twice in one frame").arg(shown(t[0])));
            seenInFrame[slot] = frames;
            ++bonesInFrame;
            double *out = values.data() + size_t(frames - 1) * perFrame +
                          (slot == rootSlot ? 0 : asf.bones[slot].firstValue);
            for (size_t i = 0; i < dofs.size(); ++i) {
                if (!number(t[i + 1], out[i]))
                    return in.fail(Tr::tr("%1 is not a finite number").arg(shown(t[i + 1])));
                out[i] *= dofs[i] <= RZ ? toRadians : 1.0;
            }
        }
    }
    if (!in.error().isEmpty())
        return false;
    if (frames == 0)
        return in.fail(Tr::tr("no frames"));
    // Bones may be left out of a frame, but a last frame shorter than all others is a cut file.
    if (frames > 1 && bonesInFrame < fewestBones)
        return in.fail(
            Tr::tr("the last frame has %1 bones, the others at least %2: truncated file?")
                .arg(bonesInFrame)
                .arg(fewestBones));
    return true;
}

} // namespace

QString findAsfForAmc(const QString &amcPath)
{
    const QFileInfo amc(amcPath);
    const QDir dir = amc.absoluteDir();
    const QStringList asfs = dir.entryList({QStringLiteral("*.asf")}, QDir::Files, QDir::Name);
    const QString base = amc.completeBaseName();
    for (const QString &candidate : {base, base.section(u'_', 0, 0)})
        for (const QString &name : asfs)
            if (QFileInfo(name).completeBaseName().compare(candidate, Qt::CaseInsensitive) == 0)
                return dir.filePath(name);
    return asfs.size() == 1 ? dir.filePath(asfs.front()) : QString();
}

Result<Motion> readAsfAmc(const QString &asfPath, const QString &amcPath, double fps)
{
    if (!std::isfinite(fps) || fps <= 0 || fps > 1e6)
        return Result<Motion>::failure(
            Tr::tr("%1: frame rate %2 is not usable").arg(QFileInfo(amcPath).fileName()).arg(fps));
    Asf asf;
    LineReader asfIn(asfPath);
    if (!asfIn.open() || !asf.parse(asfIn))
        return Result<Motion>::failure(asfIn.error());
    std::vector<double> values;
    int frames = 0;
    LineReader amcIn(amcPath);
    if (!amcIn.open() || !parseAmc(amcIn, asf, values, frames))
        return Result<Motion>::failure(amcIn.error());

    Motion motion(std::move(asf.skeleton), fps, frames);
    motion.setName(QFileInfo(amcPath).completeBaseName());
    std::vector<double> stretch(asf.bones.size(), 0.0);
    Eigen::Quaterniond m;
    Eigen::Vector3d t;
    double unused = 0.0;
    for (int f = 0; f < frames; ++f) {
        const double *v = values.data() + size_t(f) * asf.valuesPerFrame;
        // The root's channels move the whole skeleton, which the ASF's preset position and
        // orientation then place in the world.
        applyDofs(asf.rootOrder, v, m, t, unused);
        motion.translation(f, 0) = asf.position + asf.orientation * t;
        motion.rotation(f, 0) = asf.orientation * m;
        for (int index : asf.order) {
            const Bone &b = asf.bones[index];
            applyDofs(b.dofs, v + b.firstValue, m, t, stretch[index]);
            // Acclaim: bone world = parent world * C * M * C^-1, so relative to the parent joint
            // the rotation is C * M * C^-1, and dof translations move along C's axes.
            Eigen::Vector3d offset = b.axis * t;
            if (b.parent >= 0)
                offset += asf.bones[b.parent].direction *
                          (asf.bones[b.parent].length + stretch[b.parent]);
            motion.translation(f, b.joint) = offset;
            motion.rotation(f, b.joint) = (b.axis * m * b.axis.conjugate()).normalized();
            if (b.endJoint >= 0)
                motion.translation(f, b.endJoint) = b.direction * (b.length + stretch[index]);
        }
    }
    return motion;
}

} // namespace ms
