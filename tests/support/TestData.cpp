#include "TestData.h"

#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "motion/EulerAngles.h"
#include "motion/ForwardKinematics.h"

#include <QDir>
#include <QDirIterator>
#include <QFileInfo>

#include <cmath>
#include <numbers>
#include <unordered_map>

namespace ms::test {

QString dataRoot()
{
    QString root = qEnvironmentVariable("MOTIONSKETCH_DATA");
    if (root.isEmpty())
        root = QDir::homePath() + u"/.cache/motionsketch-data"_qs;
    return QFileInfo(root).isDir() ? root : QString();
}

QString dataFile(const QString &relative)
{
    const QString root = dataRoot();
    if (root.isEmpty())
        return {};
    const QString path = root + u'/' + relative;
    return QFileInfo::exists(path) ? path : QString();
}

QString bandaiFolder()
{
    return dataFile(u"bandai-namco/dataset"_qs);
}

QStringList bandaiFiles()
{
    QStringList files;
    const QString folder = bandaiFolder();
    if (folder.isEmpty())
        return files;
    QDirIterator it(folder, {u"*.bvh"_qs}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        files << it.next();
    files.sort();
    return files;
}

Motion syntheticWalk(int frames, double fps)
{
    Skeleton s;
    auto add = [&](const char *name, int parent, double x, double y, double z, bool end = false) {
        Joint j;
        j.name = QString::fromLatin1(name);
        j.parent = parent;
        j.offset = {x, y, z};
        j.endSite = end;
        return s.addJoint(j);
    };
    const int hips = add("Hips", -1, 0, 95, 0);
    const int spine = add("Spine", hips, 0, 20, 0);
    const int neck = add("Neck", spine, 0, 30, 0);
    const int head = add("Head", neck, 0, 10, 0);
    add("Head_End", head, 0, 15, 0, true);
    int arm[2], fore[2], hand[2], up[2], leg[2], foot[2];
    for (int side = 0; side < 2; ++side) {
        const double x = side == 0 ? 1 : -1;
        const char *names[2][6] = {
            {"LeftArm", "LeftForeArm", "LeftHand", "LeftUpLeg", "LeftLeg", "LeftFoot"},
            {"RightArm", "RightForeArm", "RightHand", "RightUpLeg", "RightLeg", "RightFoot"}};
        arm[side] = add(names[side][0], neck, 18 * x, -3, 0);
        fore[side] = add(names[side][1], arm[side], 28 * x, 0, 0);
        hand[side] = add(names[side][2], fore[side], 25 * x, 0, 0);
        up[side] = add(names[side][3], hips, 10 * x, -5, 0);
        leg[side] = add(names[side][4], up[side], 0, -42, 0);
        foot[side] = add(names[side][5], leg[side], 0, -42, 0);
        add(side == 0 ? "LeftToe_End" : "RightToe_End", foot[side], 0, -5, 12, true);
    }
    Motion m(s, fps, frames);
    m.setName(u"synthetic_walk"_qs);
    EulerOrder zxy;
    for (int f = 0; f < frames; ++f) {
        const double phase = 2 * std::numbers::pi * f / 30.0;
        m.translation(f, hips) = Eigen::Vector3d(0, 95 + 2 * std::sin(2 * phase), 120.0 * f / fps);
        m.rotation(f, hips) =
            quaternionFromEulerDegrees(zxy, {3 * std::sin(phase), 2, 10 * std::sin(phase)});
        for (int side = 0; side < 2; ++side) {
            const double sign = side == 0 ? 1 : -1;
            m.rotation(f, up[side]) =
                quaternionFromEulerDegrees(zxy, {0, 30 * sign * std::sin(phase), 0});
            m.rotation(f, leg[side]) =
                quaternionFromEulerDegrees(zxy, {0, 25 + 25 * std::cos(phase), 0});
            m.rotation(f, arm[side]) =
                quaternionFromEulerDegrees(zxy, {-70 * sign, -25 * sign * std::sin(phase), 5});
            m.rotation(f, fore[side]) =
                quaternionFromEulerDegrees(zxy, {0, 20 + 10 * std::sin(phase), 30 * sign});
            m.rotation(f, hand[side]) = quaternionFromEulerDegrees(zxy, {5, 0, 0});
            Q_UNUSED(foot);
        }
        m.rotation(f, head) = quaternionFromEulerDegrees(zxy, {0, 0, 15 * std::sin(phase)});
    }
    return m;
}

Result<Motion> sampleMotion(const QString &source, bool *missing)
{
    *missing = false;
    if (source == u"synthetic")
        return syntheticWalk(90, 30);
    const QString path = dataFile(source);
    if (path.isEmpty()) {
        *missing = true;
        return Result<Motion>::failure(source + u": not found"_qs);
    }
    return MotionFile::loadFirst(path);
}

std::vector<StickPose> stickTrajectory(const Motion &motion)
{
    std::vector<StickPose> poses;
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map)
        return poses;
    WorldPose pose;
    for (int f = 0; f < motion.frameCount(); ++f) {
        computeWorldPose(motion, f, pose);
        poses.push_back(map->stickPose(pose.positions));
    }
    return poses;
}

double motionBodyHeight(const Motion &motion)
{
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map)
        return 0;
    return bodyHeight(map->stickPose(worldPositions(motion, 0)));
}

double maxJointError(const Motion &a, const Motion &b, int *worstFrame, QString *worstJoint)
{
    if (a.frameCount() != b.frameCount())
        return -1;
    // Joints pair up by name; end sites, whose names some formats do not store (BVH), pair
    // up by their parent's match.
    std::unordered_map<QString, int> inB;
    for (int j = 0; j < b.jointCount(); ++j)
        inB.emplace(b.skeleton().joint(j).name, j);
    std::vector<int> match(a.jointCount(), -1);
    for (int j = 0; j < a.jointCount(); ++j) {
        const Joint &joint = a.skeleton().joint(j);
        const auto it = inB.find(joint.name);
        if (it != inB.end()) {
            match[j] = it->second;
        } else if (joint.endSite && joint.parent >= 0 && match[joint.parent] >= 0) {
            const std::vector<int> children = b.skeleton().children(match[joint.parent]);
            for (int c : children)
                if (b.skeleton().joint(c).endSite && children.size() == 1)
                    match[j] = c;
        }
    }
    const double height = motionBodyHeight(a);
    double worst = 0;
    WorldPose pa, pb;
    for (int f = 0; f < a.frameCount(); ++f) {
        computeWorldPose(a, f, pa);
        computeWorldPose(b, f, pb);
        for (int j = 0; j < a.jointCount(); ++j) {
            if (match[j] < 0)
                continue;
            const double e = (pa.positions[j] - pb.positions[match[j]]).norm();
            if (e > worst) {
                worst = e;
                if (worstFrame)
                    *worstFrame = f;
                if (worstJoint)
                    *worstJoint = a.skeleton().joint(j).name;
            }
        }
    }
    return height > 0 ? worst / height : worst;
}

} // namespace ms::test
