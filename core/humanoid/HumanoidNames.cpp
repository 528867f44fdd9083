// Recognises stick joints by the joint names that animation packages and mocap databases use.

#include "humanoid/HumanoidDetection.h"

#include <QRegularExpression>

#include <array>
#include <climits>
#include <tuple>

namespace ms::detail {

namespace {

enum class Side { None, Left, Right };

struct ParsedName
{
    Side side = Side::None;
    QString base; // lower case, side and separators and numbers removed: "upperarm"
    // Rigify's spine is one chain of numbered bones: "spine" is the hips, "spine.004" the neck
    // and "spine.006" the head. -1 for other names.
    int rigifySpine = -1;
    // A Rigify generated rig's ORG- bones copy its DEF- (deforming) ones: the DEF- bone wins.
    bool original = false;
};

// ASF bone names glue the side to the bone: "lhumerus", "rfemur".
const QStringList &asfBones()
{
    static const QStringList bones = {u"hipjoint"_qs, u"femur"_qs,    u"tibia"_qs,   u"foot"_qs,
                                      u"toes"_qs,     u"clavicle"_qs, u"humerus"_qs, u"radius"_qs,
                                      u"wrist"_qs,    u"hand"_qs,     u"fingers"_qs, u"thumb"_qs};
    return bones;
}

ParsedName parse(QString name)
{
    ParsedName parsed;
    // Namespaces ("mixamorig:Hips", "Character1:LeftArm") say nothing about the joint, nor do
    // the prefixes packages put before every bone: 3ds Max Biped's "Bip01 ", Character
    // Creator's "CC_Base_", VRM's "J_Bip_", HumanIK's "Character1_", Rigify's "DEF-"/"ORG-".
    name = name.mid(name.lastIndexOf(u':') + 1);
    static const QRegularExpression prefix(
        u"^(bip0*1\\s*|cc_base_|j_bip_|character\\d*_|def-|org-)"_qs,
        QRegularExpression::CaseInsensitiveOption);
    const QRegularExpressionMatch prefixMatch = prefix.match(name);
    if (prefixMatch.hasMatch()) {
        parsed.original = prefixMatch.captured(1).compare(u"org-"_qs, Qt::CaseInsensitive) == 0;
        name = name.mid(prefixMatch.capturedLength());
    }
    static const QRegularExpression rigifySpine(u"^spine(?:\\.00([0-9]))?$"_qs);
    if (const QRegularExpressionMatch m = rigifySpine.match(name); m.hasMatch())
        parsed.rigifySpine = m.capturedLength(1) ? m.captured(1).toInt() : 0;
    // Split camelCase and letter/digit boundaries, then on separators.
    static const QRegularExpression camel(u"([a-z])([A-Z])"_qs);
    static const QRegularExpression digits(u"([A-Za-z])([0-9])"_qs);
    name.replace(camel, u"\\1 \\2"_qs);
    name.replace(digits, u"\\1 \\2"_qs);
    static const QRegularExpression separators(u"[\\s_.\\-|]+"_qs);
    const QStringList tokens = name.toLower().split(separators, Qt::SkipEmptyParts);

    for (const QString &token : tokens) {
        if (token == u"left" || token == u"l" || token == u"lf") {
            parsed.side = Side::Left;
        } else if (token == u"right" || token == u"r" || token == u"rt") {
            parsed.side = Side::Right;
        } else if (token.front().isDigit() || token == u"c") { // VRM's "C_" is the centre line
            continue;
        } else if (tokens.size() == 1 && token.size() > 1 &&
                   (token[0] == u'l' || token[0] == u'r') && asfBones().contains(token.mid(1))) {
            parsed.side = token[0] == u'l' ? Side::Left : Side::Right;
            parsed.base = token.mid(1);
        } else {
            parsed.base += token;
        }
    }
    return parsed;
}

struct Rule
{
    StickJoint left;  // the joint for Side::Left (or the only joint, for the centre line)
    StickJoint right; // the joint for Side::Right
    bool sided;
    QStringList bases; // in order of preference
};

const std::vector<Rule> &rules()
{
    using S = StickJoint;
    static const std::vector<Rule> table = {
        {S::Pelvis, S::Pelvis, false, {u"hips"_qs, u"pelvis"_qs, u"hip"_qs}},
        {S::Neck,
         S::Neck,
         false,
         {u"neck"_qs, u"lowerneck"_qs, u"neckbase"_qs, u"necklower"_qs, u"necktwist"_qs}},
        {S::Head, S::Head, false, {u"head"_qs}},
        {S::LeftShoulder,
         S::RightShoulder,
         true,
         {u"upperarm"_qs, u"arm"_qs, u"humerus"_qs, u"uparm"_qs, u"shldrbend"_qs, u"shldr"_qs,
          u"shoulder"_qs}},
        {S::LeftElbow,
         S::RightElbow,
         true,
         {u"forearm"_qs, u"lowerarm"_qs, u"radius"_qs, u"forearmbend"_qs, u"elbow"_qs}},
        {S::LeftWrist, S::RightWrist, true, {u"wrist"_qs, u"hand"_qs}},
        {S::LeftHip,
         S::RightHip,
         true,
         {u"upleg"_qs, u"upperleg"_qs, u"thigh"_qs, u"femur"_qs, u"thighbend"_qs, u"hip"_qs}},
        {S::LeftKnee,
         S::RightKnee,
         true,
         {u"leg"_qs, u"lowerleg"_qs, u"calf"_qs, u"shin"_qs, u"tibia"_qs, u"knee"_qs}},
        {S::LeftAnkle, S::RightAnkle, true, {u"foot"_qs, u"ankle"_qs}},
    };
    return table;
}

} // namespace

StickJointIndices matchJointNames(const Skeleton &skeleton)
{
    StickJointIndices result;
    result.fill(-1);
    // Best (preference, ORG- copy, depth) so far per stick joint: an earlier base wins, then a
    // deforming bone, then the joint nearest the root ("Neck" before "Neck1", "Hand" before a
    // finger called "HandIndex", "upper_arm.L" before its twist segment "upper_arm.L.001").
    using Rank = std::tuple<int, bool, int>;
    std::array<Rank, kStickJointCount> best;
    best.fill({INT_MAX, true, INT_MAX});
    auto offer = [&](StickJoint target, int preference, const ParsedName &name, int j) {
        const Rank rank{preference, name.original, skeleton.depth(j)};
        if (rank < best[toIndex(target)]) {
            best[toIndex(target)] = rank;
            result[toIndex(target)] = j;
        }
    };

    for (int j = 0; j < skeleton.jointCount(); ++j) {
        if (skeleton.joint(j).endSite || skeleton.joint(j).name.startsWith(u"MCH-"))
            continue;
        const ParsedName name = parse(skeleton.joint(j).name);
        // After every named base: a rig that calls its hips "Hips" and has a "Spine" above
        // them keeps its hips.
        constexpr int kRigify = 100;
        if (name.rigifySpine == 0)
            offer(StickJoint::Pelvis, kRigify, name, j);
        else if (name.rigifySpine == 4)
            offer(StickJoint::Neck, kRigify, name, j);
        else if (name.rigifySpine == 6)
            offer(StickJoint::Head, kRigify, name, j);
        // "root" last of all: CMU's ASF root is the pelvis, but Rigify's generated rigs and
        // game rigs have a "root" control at the floor above their hips.
        if (name.base == u"root" && name.side == Side::None)
            offer(StickJoint::Pelvis, 2 * kRigify, name, j);
        for (const Rule &rule : rules()) {
            const int preference = rule.bases.indexOf(name.base);
            if (preference < 0)
                continue;
            if (rule.sided == (name.side == Side::None))
                continue;
            offer(name.side == Side::Right ? rule.right : rule.left, preference, name, j);
        }
    }
    return result;
}

} // namespace ms::detail
