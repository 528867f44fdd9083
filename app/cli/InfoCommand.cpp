#include "cli/Cli.h"

#include "compose/Character.h"
#include "compose/ReferencePose.h"
#include "humanoid/HumanoidMap.h"
#include "humanoid/HumanoidMapFile.h"
#include "io/MotionFile.h"
#include "motion/Units.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>

namespace ms {

namespace {

// The motion as `info --json` gives it, and (for the text) its reference pose in words.
QJsonObject describe(const Motion &motion, const QString &path, QString &description)
{
    QJsonObject o;
    o[u"name"_qs] = motion.name();
    o[u"joints"_qs] = motion.jointCount();
    o[u"frames"_qs] = motion.frameCount();
    o[u"fps"_qs] = motion.fps();
    o[u"duration"_qs] = motion.duration();
    const LengthUnit unit = lengthUnitOf(motion);
    o[u"unit"_qs] = QJsonObject{
        {u"name"_qs, unit.name()}, {u"metres"_qs, unit.meters}, {u"declared"_qs, unit.declared}};
    o[u"height_m"_qs] = standingHeight(motion) * unit.meters;
    QJsonArray joints;
    for (const Joint &j : motion.skeleton().joints()) {
        QJsonObject joint{{u"name"_qs, j.name}, {u"parent"_qs, j.parent}};
        if (j.endSite)
            joint[u"end_site"_qs] = true;
        joints.append(joint);
    }
    o[u"skeleton"_qs] = joints;
    o[u"signature"_qs] = motion.skeleton().signature();
    // A hand-made map beside the file (Character::mapFileFor) is the one the file is used with.
    const QString mapFile = Character::mapFileFor(path);
    const Result<HumanoidMap> map = QFileInfo::exists(mapFile)
                                        ? HumanoidMapFile::read(mapFile, motion)
                                        : HumanoidMap::detect(motion);
    QJsonObject humanoid{{u"ok"_qs, map.ok()}};
    if (map) {
        humanoid[u"source"_qs] = map->sourceName();
        QJsonObject joints2;
        for (int i = 0; i < kStickJointCount; ++i)
            joints2[stickJointName(StickJoint(i))] =
                motion.skeleton().joint(map->joint(StickJoint(i))).name;
        humanoid[u"map"_qs] = joints2;
        // What retargeting onto this rig will keep as its pose (Character::load's default).
        const ReferencePose reference = detectReferencePose(motion, *map);
        humanoid[u"reference_pose"_qs] =
            QJsonObject{{u"pose"_qs, reference.kindToken()},
                        {u"frame"_qs, reference.frame < 0 ? QJsonValue() : reference.frame}};
        description = reference.description();
    } else {
        humanoid[u"error"_qs] = map.error();
    }
    o[u"humanoid"_qs] = humanoid;
    return o;
}

} // namespace

int Cli::info(const QStringList &args)
{
    if (args.size() != 1)
        return fail(QCoreApplication::translate("Cli", "info takes one FILE"));
    const Result<std::vector<Motion>> motions = MotionFile::load(args.front());
    if (!motions)
        return fail(motions.error());
    QJsonArray list;
    QStringList references;
    for (const Motion &m : *motions)
        list.append(describe(m, args.front(), references.emplace_back()));
    if (json()) {
        printJson({{u"path"_qs, args.front()}, {u"motions"_qs, list}});
        return 0;
    }
    for (qsizetype k = 0; k < list.size(); ++k) {
        const QJsonObject m = list[k].toObject();
        out() << QCoreApplication::translate("Cli", "%1: %2 joints, %3 frames at %4 fps (%5 s)\n")
                     .arg(m[u"name"_qs].toString(), QString::number(m[u"joints"_qs].toInt()),
                          QString::number(m[u"frames"_qs].toInt()),
                          QString::number(m[u"fps"_qs].toDouble()),
                          QString::number(m[u"duration"_qs].toDouble(), 'f', 2));
        const QJsonObject unit = m[u"unit"_qs].toObject();
        out() << (unit[u"declared"_qs].toBool()
                      ? QCoreApplication::translate("Cli", "  %1 m tall (lengths in %2)\n")
                      : QCoreApplication::translate("Cli",
                                                    "  %1 m tall (lengths in %2, by its size)\n"))
                     .arg(m[u"height_m"_qs].toDouble(), 0, 'f', 2)
                     .arg(unit[u"name"_qs].toString());
        const QJsonObject h = m[u"humanoid"_qs].toObject();
        if (h[u"ok"_qs].toBool()) {
            // The source stays the JSON's token (names, topology, user).
            out() << QCoreApplication::translate("Cli", "  humanoid (by %1):")
                         .arg(h[u"source"_qs].toString());
            const QJsonObject map = h[u"map"_qs].toObject();
            for (int i = 0; i < kStickJointCount; ++i) {
                const QString stick = stickJointName(StickJoint(i));
                out() << (i % 5 == 0 ? "\n    " : ", ") << stick << "=" << map[stick].toString();
            }
            out()
                << "\n"
                << QCoreApplication::translate("Cli", "  reference pose: %1\n").arg(references[k]);
        } else {
            out() << "  " << h[u"error"_qs].toString() << "\n";
        }
    }
    out().flush();
    return 0;
}

} // namespace ms
