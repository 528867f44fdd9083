#include "io/BvhReader.h"

#include "motion/EulerAngles.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <charconv>
#include <cmath>
#include <numbers>
#include <string_view>

namespace ms {

namespace {

// Hard limits so that a hostile header cannot make us allocate gigabytes.
constexpr int kMaxJoints = 4096;
// Joints are read recursively; a body is a few dozen deep. A hostile file nested thousands
// deep would overflow the stack of a worker thread first.
constexpr int kMaxDepth = 256;
constexpr qint64 kMaxValues = 400'000'000;

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(BvhReader)
};

// No fixed underlying type: lupdate loses track of the classes after an unscoped enum that
// has one, and files their strings under wrong contexts.
enum Channel { Xpos, Ypos, Zpos, Xrot, Yrot, Zrot };

struct JointChannels
{
    int joint = -1;
    std::vector<Channel> channels;
};

class Parser
{
public:
    Parser(const QByteArray &text, const QString &name)
        : m_text(text.constData(), text.size()), m_name(name)
    {
    }

    Result<Motion> run();

private:
    std::string_view token();
    bool expect(std::string_view word);
    bool number(double &value);
    bool integer(long long &value);
    Result<Motion> fail(const QString &message) const;
    int line() const;
    bool parseJoint(int parent, bool isRoot, int depth = 0);

    std::string_view m_text;
    size_t m_pos = 0;
    QString m_name;
    QString m_error;
    Skeleton m_skeleton;
    std::vector<JointChannels> m_channels;
    int m_channelCount = 0;
};

int Parser::line() const
{
    int n = 1;
    for (size_t i = 0; i < m_pos && i < m_text.size(); ++i)
        n += m_text[i] == '\n';
    return n;
}

Result<Motion> Parser::fail(const QString &message) const
{
    return Result<Motion>::failure(Tr::tr("%1, line %2: %3").arg(m_name).arg(line()).arg(message));
}

std::string_view Parser::token()
{
    const size_t n = m_text.size();
    while (m_pos < n && static_cast<unsigned char>(m_text[m_pos]) <= ' ')
        ++m_pos;
    const size_t start = m_pos;
    while (m_pos<n &&static_cast<unsigned char>(m_text[m_pos])> ' ')
        ++m_pos;
    return m_text.substr(start, m_pos - start);
}

bool Parser::expect(std::string_view word)
{
    const std::string_view t = token();
    if (t == word)
        return true;
    if (t.empty()) {
        m_error = Tr::tr("the file ends too early");
        return false;
    }
    m_error = Tr::tr("expected \"%1\", found \"%2\"")
                  .arg(QString::fromLatin1(word.data(), qsizetype(word.size())),
                       QString::fromUtf8(t.data(), qsizetype(std::min<size_t>(t.size(), 40))));
    return false;
}

bool Parser::number(double &value)
{
    const std::string_view t = token();
    const char *first = t.data();
    const char *last = first + t.size();
    if (first != last && *first == '+')
        ++first;
    const auto [end, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || end != last || t.empty()) {
        m_error =
            t.empty()
                ? Tr::tr("the file ends too early")
                : Tr::tr("\"%1\" is not a number")
                      .arg(QString::fromUtf8(t.data(), qsizetype(std::min<size_t>(t.size(), 40))));
        return false;
    }
    if (!std::isfinite(value)) {
        m_error = Tr::tr("a value is not finite (NaN or infinity)");
        return false;
    }
    return true;
}

bool Parser::integer(long long &value)
{
    const std::string_view t = token();
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size() || t.empty()) {
        m_error = Tr::tr("expected a whole number");
        return false;
    }
    return true;
}

bool Parser::parseJoint(int parent, bool isRoot, int depth)
{
    Joint joint;
    joint.parent = parent;
    // "End Site" is the only two-word name; other names are one token (spaces are not legal).
    const std::string_view nameToken = token();
    joint.name = QString::fromUtf8(nameToken.data(), qsizetype(nameToken.size()));
    if (m_skeleton.jointCount() >= kMaxJoints) {
        m_error = Tr::tr("more than %1 joints").arg(kMaxJoints);
        return false;
    }
    if (depth > kMaxDepth) {
        m_error = Tr::tr("joints nested more than %1 deep").arg(kMaxDepth);
        return false;
    }
    if (!expect("{") || !expect("OFFSET"))
        return false;
    for (int k = 0; k < 3; ++k)
        if (!number(joint.offset[k]))
            return false;
    const int index = m_skeleton.addJoint(joint);

    std::string_view t = token();
    if (t == "CHANNELS") {
        long long count = 0;
        if (!integer(count))
            return false;
        if (count < 0 || count > 6) {
            m_error = Tr::tr("joint \"%1\" has %2 channels").arg(joint.name).arg(count);
            return false;
        }
        JointChannels jc;
        jc.joint = index;
        for (long long c = 0; c < count; ++c) {
            const std::string_view ch = token();
            static constexpr std::string_view names[] = {"Xposition", "Yposition", "Zposition",
                                                         "Xrotation", "Yrotation", "Zrotation"};
            int found = -1;
            for (int k = 0; k < 6; ++k)
                if (ch == names[k])
                    found = k;
            if (found < 0) {
                m_error = Tr::tr("unknown channel \"%1\"")
                              .arg(QString::fromUtf8(ch.data(), qsizetype(ch.size())));
                return false;
            }
            jc.channels.push_back(static_cast<Channel>(found));
        }
        m_channelCount += int(count);
        m_channels.push_back(std::move(jc));
        t = token();
    } else if (isRoot) {
        m_error = Tr::tr("the root has no CHANNELS");
        return false;
    }

    while (t != "}") {
        if (t == "JOINT") {
            if (!parseJoint(index, false, depth + 1))
                return false;
        } else if (t == "End") {
            if (!expect("Site") || !expect("{") || !expect("OFFSET"))
                return false;
            Joint end;
            end.parent = index;
            end.endSite = true;
            end.name = joint.name + QStringLiteral("_End");
            for (int k = 0; k < 3; ++k)
                if (!number(end.offset[k]))
                    return false;
            if (!expect("}"))
                return false;
            m_skeleton.addJoint(end);
        } else {
            m_error = t.empty() ? Tr::tr("the hierarchy ends too early")
                                : Tr::tr("unexpected \"%1\" in joint \"%2\"")
                                      .arg(QString::fromUtf8(
                                               t.data(), qsizetype(std::min<size_t>(t.size(), 40))),
                                           joint.name);
            return false;
        }
        t = token();
    }
    return true;
}

Result<Motion> Parser::run()
{
    if (!expect("HIERARCHY"))
        return fail(Tr::tr("not a BVH file: %1").arg(m_error));
    if (!expect("ROOT"))
        return fail(m_error);
    if (!parseJoint(-1, true))
        return fail(m_error);
    std::string_view t = token();
    // Multiple roots are legal BVH but rare; we keep the first skeleton only.
    if (t == "ROOT")
        return fail(Tr::tr("files with several ROOT skeletons are not supported"));
    if (t != "MOTION")
        return fail(Tr::tr("expected MOTION after the hierarchy"));
    long long frames = 0;
    if (!expect("Frames:") || !integer(frames))
        return fail(m_error);
    double frameTime = 0;
    if (!expect("Frame") || !expect("Time:") || !number(frameTime))
        return fail(m_error);
    if (frames <= 0)
        return fail(Tr::tr("the motion has no frames"));
    // 10 kHz is beyond any capture; a smaller frame time is a broken or hostile file.
    if (!(frameTime >= 1e-4) || frameTime > 10)
        return fail(Tr::tr("frame time %1 s is not usable (from 0.0001 to 10 s)").arg(frameTime));
    if (frames * frameTime > Motion::kMaxDuration)
        return fail(Tr::tr("%1 frames of %2 s would last %3 hours")
                        .arg(frames)
                        .arg(frameTime)
                        .arg(frames * frameTime / 3600, 0, 'f', 1));
    // Every value takes at least two bytes ("0 "): a count beyond that is a lie, and we say so
    // before allocating anything for it.
    const long long values = frames * std::max(1, m_channelCount);
    const long long remaining = static_cast<long long>(m_text.size() - m_pos);
    if (values > kMaxValues || values > remaining / 2 + 1 ||
        frames * m_skeleton.jointCount() > Motion::kMaxSamples)
        return fail(
            Tr::tr("the header declares %1 frames but the file is too short for them").arg(frames));

    const int frameCount = int(frames);
    Motion motion(std::move(m_skeleton), 1.0 / frameTime, frameCount);
    // Snap 0.0333333 to exactly 30 fps and the like: frame rates are whole numbers in practice.
    const double rounded = std::round(motion.fps());
    if (std::abs(motion.fps() - rounded) < 2e-4 * rounded)
        motion.setFps(rounded);

    for (int f = 0; f < frameCount; ++f) {
        for (const JointChannels &jc : m_channels) {
            Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
            Eigen::Vector3d &translation = motion.translation(f, jc.joint);
            for (Channel c : jc.channels) {
                double v;
                if (!number(v))
                    return fail(
                        Tr::tr("frame %1 of %2: %3").arg(f + 1).arg(frameCount).arg(m_error));
                if (c <= Zpos) {
                    translation[c] = v;
                } else {
                    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(v * (std::numbers::pi / 180.0),
                                                                 Eigen::Vector3d::Unit(c - Xrot)));
                }
            }
            motion.rotation(f, jc.joint) = q;
        }
    }
    return motion;
}

} // namespace

Result<Motion> BvhReader::readFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Result<Motion>::failure(Tr::tr("%1: %2").arg(path, file.errorString()));
    if (file.size() > (qint64(2) << 30))
        return Result<Motion>::failure(Tr::tr("%1: larger than 2 GB").arg(path));
    return read(file.readAll(), QFileInfo(path).fileName());
}

Result<Motion> BvhReader::read(const QByteArray &text, const QString &name)
{
    Parser parser(text, name);
    Result<Motion> motion = parser.run();
    if (motion)
        motion->setName(QFileInfo(name).completeBaseName());
    return motion;
}

} // namespace ms
