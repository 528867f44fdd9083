#include "humanoid/HumanoidMapFile.h"

#include "motion/Motion.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(HumanoidMapFile)
};

const QString kFormat = u"motionsketch-humanoid-map"_qs;
constexpr qint64 kMaxBytes = 1024 * 1024;

} // namespace

Result<HumanoidMap> HumanoidMapFile::read(const QString &path, const Motion &rig)
{
    using R = Result<HumanoidMap>;
    const QString name = QFileInfo(path).fileName();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return R::failure(Tr::tr("%1: %2").arg(name, file.errorString()));
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(file.read(kMaxBytes), &error);
    if (error.error != QJsonParseError::NoError || !document.isObject())
        return R::failure(Tr::tr("%1: not JSON (%2)").arg(name, error.errorString()));
    const QJsonObject root = document.object();
    if (root.value(u"format"_qs).toString() != kFormat || !root.value(u"joints"_qs).isObject())
        return R::failure(Tr::tr("%1: not a humanoid map (no \"format\": \"%2\" and \"joints\")")
                              .arg(name, kFormat));
    const QJsonObject joints = root.value(u"joints"_qs).toObject();

    const Result<HumanoidMap> detected = HumanoidMap::detect(rig);
    QStringList names = detected ? detected->jointNames(rig.skeleton()) : QStringList();
    while (names.size() < kStickJointCount)
        names << QString();
    for (auto it = joints.begin(); it != joints.end(); ++it) {
        int stick = -1;
        for (int i = 0; i < kStickJointCount; ++i)
            if (stickJointName(StickJoint(i)) == it.key())
                stick = i;
        if (stick < 0)
            return R::failure(Tr::tr("%1: \"%2\" is not one of the body's joints (Head, Neck, "
                                     "Pelvis, LeftShoulder, ... RightAnkle)")
                                  .arg(name, it.key()));
        if (!it.value().isString())
            return R::failure(Tr::tr("%1: %2 is not given a joint name").arg(name, it.key()));
        names[stick] = it.value().toString();
    }
    for (int i = 0; i < kStickJointCount; ++i)
        if (names[i].isEmpty())
            return R::failure(Tr::tr("%1: no joint for %2, and the rig does not say")
                                  .arg(name, stickJointName(StickJoint(i))));
    Result<HumanoidMap> map = HumanoidMap::fromJointNames(rig.skeleton(), names);
    if (!map)
        return R::failure(Tr::tr("%1: %2").arg(name, map.error()));
    return map;
}

Status HumanoidMapFile::write(const QString &path, const HumanoidMap &map, const Skeleton &skeleton)
{
    QJsonObject joints;
    for (int i = 0; i < kStickJointCount; ++i)
        joints[stickJointName(StickJoint(i))] = skeleton.joint(map.joint(StickJoint(i))).name;
    const QJsonObject root{{u"format"_qs, kFormat}, {u"version"_qs, 1}, {u"joints"_qs, joints}};
    QSaveFile file(path);
    const QByteArray data = QJsonDocument(root).toJson();
    if (!file.open(QIODevice::WriteOnly) || file.write(data) != data.size() || !file.commit())
        return Status::failure(Tr::tr("%1: %2").arg(path, file.errorString()));
    return {};
}

} // namespace ms
