#include "io/AssimpImporter.h"

#include "io/AssimpPrecheck.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(AssimpImporter)
};

QString nameOf(const aiNode *node)
{
    return QString::fromUtf8(node->mName.C_Str());
}

Eigen::Vector3d toEigen(const aiVector3D &v)
{
    return {v.x, v.y, v.z};
}

Eigen::Quaterniond toEigen(const aiQuaternion &q)
{
    return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
}

void decompose(const aiMatrix4x4 &m, Eigen::Vector3d &t, Eigen::Quaterniond &r, double &scale)
{
    aiVector3D s, p;
    aiQuaternion q;
    m.Decompose(s, q, p);
    t = toEigen(p);
    r = toEigen(q);
    scale = (std::abs(s.x) + std::abs(s.y) + std::abs(s.z)) / 3.0;
}

aiMatrix4x4 globalTransform(const aiNode *node)
{
    aiMatrix4x4 m;
    for (; node; node = node->mParent)
        m = node->mTransformation * m;
    return m;
}

// Frame rates files are made at, lowest first.
constexpr double kCommonRates[] = {24, 25, 30, 48, 50, 60, 90, 100, 120, 240};

// Frame rates are whole numbers (or NTSC's) in practice: snap an estimate to a common one.
double snapFrameRate(double fps)
{
    for (const double common : kCommonRates)
        if (std::abs(fps - common) < 0.005 * common)
            return common;
    for (const double ntsc : {23.976, 29.97, 59.94})
        if (std::abs(fps - ntsc) < 0.005 * ntsc)
            return ntsc;
    return std::max(1.0, std::round(fps));
}

const aiNode *lowestCommonAncestor(const std::vector<const aiNode *> &nodes)
{
    if (nodes.empty())
        return nullptr;
    std::vector<const aiNode *> path;
    for (const aiNode *n = nodes.front(); n; n = n->mParent)
        path.push_back(n);
    std::reverse(path.begin(), path.end()); // root first
    size_t common = path.size();
    for (const aiNode *node : nodes) {
        std::vector<const aiNode *> other;
        for (const aiNode *n = node; n; n = n->mParent)
            other.push_back(n);
        std::reverse(other.begin(), other.end());
        size_t k = 0;
        while (k < common && k < other.size() && other[k] == path[k])
            ++k;
        common = k;
    }
    return common ? path[common - 1] : nullptr;
}

Eigen::Vector3d interpolate(const aiVector3D &a, const aiVector3D &b, double t)
{
    return (1 - t) * toEigen(a) + t * toEigen(b);
}

Eigen::Quaterniond interpolate(const aiQuaternion &a, const aiQuaternion &b, double t)
{
    return toEigen(a).slerp(t, toEigen(b));
}

// The channel's value at time: linear between the keys around it, held before the first and
// after the last.
// `stepped`: each key holds until the next (glTF's STEP interpolation, a blocking pass).
template <typename Key> auto sample(const Key *keys, unsigned count, double time, bool stepped)
{
    // A key within a thousandth of a tick counts as reached: frame times are sampled by
    // multiplication, key times were written by addition.
    const Key *it = std::upper_bound(keys, keys + count, time + 1e-3,
                                     [](double t, const Key &k) { return t < k.mTime; });
    const size_t a = it == keys ? 0 : size_t(it - keys - 1);
    const size_t b = std::min<size_t>(a + 1, count - 1);
    const Key &ka = keys[a], &kb = keys[b];
    const double t = (stepped || b == a || kb.mTime <= ka.mTime || time <= ka.mTime)
                         ? 0.0
                         : std::clamp((time - ka.mTime) / (kb.mTime - ka.mTime), 0.0, 1.0);
    return interpolate(ka.mValue, kb.mValue, t);
}

// The lowest common rate at which every key time falls on a frame and no two keys share one:
// the rate of a key-reduced file (keys 9 frames apart at 24 fps, where the spacing says 2.7).
// 0 when none fits.
double rateOnWhichKeysFall(const std::vector<double> &times, double ticksPerSecond)
{
    for (const double rate : kCommonRates) {
        const double ticksPerFrame = ticksPerSecond / rate;
        bool fits = true;
        for (size_t i = 0; fits && i < times.size(); ++i) {
            const double frame = (times[i] - times.front()) / ticksPerFrame;
            fits = std::abs(frame - std::round(frame)) < 0.01 &&
                   (i == 0 || times[i] - times[i - 1] > 0.5 * ticksPerFrame);
        }
        if (fits)
            return rate;
    }
    return 0;
}

// The channels of one glTF animation that step (interpolation STEP), as node name and whether
// it is the rotation (else the translation): assimp reads their keys but not how they join.
std::set<std::pair<QString, bool>> steppedChannels(const QJsonObject &gltf, unsigned animation)
{
    std::set<std::pair<QString, bool>> stepped;
    const QJsonObject anim = gltf.value(u"animations").toArray().at(animation).toObject();
    const QJsonArray samplers = anim.value(u"samplers").toArray();
    const QJsonArray nodes = gltf.value(u"nodes").toArray();
    for (const QJsonValue &c : anim.value(u"channels").toArray()) {
        const QJsonObject channel = c.toObject();
        const QJsonObject target = channel.value(u"target").toObject();
        const QString path = target.value(u"path").toString();
        const QString interpolation = samplers.at(channel.value(u"sampler").toInt(-1))
                                          .toObject()
                                          .value(u"interpolation")
                                          .toString();
        if (interpolation != u"STEP" || (path != u"rotation" && path != u"translation"))
            continue;
        const QString node =
            nodes.at(target.value(u"node").toInt(-1)).toObject().value(u"name").toString();
        if (!node.isEmpty())
            stepped.insert({node, path == u"rotation"});
    }
    return stepped;
}

struct Rig
{
    Skeleton skeleton;
    std::vector<const aiNode *> nodes; // per joint
    // Per joint, the scale its parent's frame has within the rig (nodes' own scales multiplied
    // down the hierarchy): Blender's FBX armature is a node scaled 100 times over bones in
    // metres, and the Motion model keeps no scale, so lengths are multiplied out.
    std::vector<double> parentScale;
    aiMatrix4x4 above; // global transform of the root's parent
};

// The joints: the smallest subtree holding every driven node, without mesh-only leaves.
Rig buildRig(const aiScene *scene, const std::set<const aiNode *> &driven)
{
    Rig rig;
    const aiNode *root = lowestCommonAncestor({driven.begin(), driven.end()});
    if (!root)
        return rig;
    if (root->mParent)
        rig.above = globalTransform(root->mParent);
    Q_UNUSED(scene);

    std::map<const aiNode *, bool> keep;
    // Post-order: a node is kept if it or a descendant is driven, or if it carries no mesh: a
    // bone that a key-reduced take leaves still (a finger, a toe) is still a joint; leaves
    // without meshes under a kept parent are kept too (end sites carry the head top and finger
    // tips).
    std::function<bool(const aiNode *)> mark = [&](const aiNode *node) {
        bool any = driven.count(node) > 0;
        bool meshes = node->mNumMeshes > 0;
        for (unsigned c = 0; c < node->mNumChildren; ++c)
            any = mark(node->mChildren[c]) || any;
        keep[node] = any || (!meshes && node->mNumChildren > 0);
        return keep[node];
    };
    mark(root);

    double scale;
    Eigen::Vector3d aboveT;
    Eigen::Quaterniond aboveR;
    decompose(rig.above, aboveT, aboveR, scale);
    std::vector<std::pair<const aiNode *, int>> stack{{root, -1}};
    std::vector<double> ownScale; // per joint: its frame's scale within the rig
    while (!stack.empty()) {
        auto [node, parent] = stack.back();
        stack.pop_back();
        Joint joint;
        joint.name = nameOf(node);
        joint.parent = parent;
        double nodeScale;
        decompose(node->mTransformation, joint.offset, joint.restRotation, nodeScale);
        const double parentScale = parent >= 0 ? ownScale[size_t(parent)] : 1.0;
        joint.offset *= parentScale;
        joint.endSite = !driven.count(node) && node->mNumChildren == 0;
        const int index = rig.skeleton.addJoint(joint);
        rig.nodes.push_back(node);
        rig.parentScale.push_back(parentScale);
        ownScale.push_back(parentScale *
                           (std::isfinite(nodeScale) && nodeScale > 0 ? nodeScale : 1.0));
        for (unsigned c = node->mNumChildren; c-- > 0;) {
            const aiNode *child = node->mChildren[c];
            const bool leafMarker = child->mNumChildren == 0 && child->mNumMeshes == 0;
            if (keep[child] || leafMarker)
                stack.push_back({child, index});
        }
    }
    return rig;
}

// Puts the transform above the rig's root into the root, and its scale into every length, so
// that world positions are those assimp's scene gives.
void applyAbove(Motion &motion, const aiMatrix4x4 &above)
{
    Eigen::Vector3d t;
    Eigen::Quaterniond r;
    double s;
    decompose(above, t, r, s);
    Skeleton &skeleton = motion.skeleton();
    for (int j = 0; j < skeleton.jointCount(); ++j)
        skeleton.joint(j).offset *= s;
    skeleton.joint(0).offset = t + r * skeleton.joint(0).offset;
    skeleton.joint(0).restRotation = r * skeleton.joint(0).restRotation;
    for (int f = 0; f < motion.frameCount(); ++f) {
        for (int j = 1; j < skeleton.jointCount(); ++j)
            motion.translation(f, j) *= s;
        motion.translation(f, 0) = t + r * (s * motion.translation(f, 0));
        motion.rotation(f, 0) = r * motion.rotation(f, 0);
    }
}

// How the file counts time. FBX: assimp's ticks are the file's frames at the rate of its own
// time mode, so a key-reduced take (keys only where a curve changes) plays as authored; other
// formats: ticks as the file gives them, frames at the typical spacing of the keys.
enum class KeyTimes { Frames, Ticks };

Result<Motion> convertAnimation(const aiScene *scene, const aiAnimation *animation,
                                const QString &name, KeyTimes keyTimes,
                                const std::set<std::pair<QString, bool>> &stepped)
{
    std::set<const aiNode *> driven;
    std::map<const aiNode *, const aiNodeAnim *> channels;
    std::vector<double> times, heldTimes;
    for (unsigned c = 0; c < animation->mNumChannels; ++c) {
        const aiNodeAnim *channel = animation->mChannels[c];
        const aiNode *node = scene->mRootNode->FindNode(channel->mNodeName);
        if (!node || (!channel->mNumPositionKeys && !channel->mNumRotationKeys))
            continue;
        driven.insert(node);
        channels[node] = channel;
        // A single key holds all along, wherever it is: assimp gives a glTF node that only
        // turns one at time 0 for its place, which would stretch a take that starts later.
        for (unsigned k = 0; k < channel->mNumRotationKeys; ++k)
            (channel->mNumRotationKeys > 1 ? times : heldTimes)
                .push_back(channel->mRotationKeys[k].mTime);
        for (unsigned k = 0; k < channel->mNumPositionKeys; ++k)
            (channel->mNumPositionKeys > 1 ? times : heldTimes)
                .push_back(channel->mPositionKeys[k].mTime);
    }
    if (times.empty())
        times = heldTimes;
    if (driven.empty())
        return Result<Motion>::failure(
            Tr::tr("%1: the animation drives no node of the scene").arg(name));
    for (double t : times)
        if (!std::isfinite(t))
            return Result<Motion>::failure(Tr::tr("%1: a key time is not finite").arg(name));

    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(),
                            [](double a, double b) { return std::abs(a - b) < 1e-9; }),
                times.end());
    const double ticksPerSecond =
        animation->mTicksPerSecond > 0 ? animation->mTicksPerSecond : 25.0;
    // The file's frame rate: the common rate its keys fall on, else the typical spacing of its
    // keys. Frames are sampled at that spacing in ticks (not at 1/fps seconds) so that keys stay
    // exact when the rate was snapped, as for a BVH frame time of 0.0083333 s.
    double ticksPerFrame = ticksPerSecond / 30.0;
    // assimp gives an FBX without a time mode (FBX 6, or mode 0) 1 tick per second: that, and
    // key times off whole ticks, are no frames to trust.
    const bool wholeTicks = std::all_of(
        times.begin(), times.end(), [](double t) { return std::abs(t - std::round(t)) < 1e-3; });
    if (keyTimes == KeyTimes::Frames && animation->mTicksPerSecond > 1.5 &&
        animation->mTicksPerSecond <= 480 && wholeTicks) {
        ticksPerFrame = 1;
    } else if (times.size() > 1) {
        std::vector<double> gaps;
        for (size_t i = 1; i < times.size(); ++i)
            gaps.push_back(times[i] - times[i - 1]);
        std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
        ticksPerFrame = gaps[gaps.size() / 2];
        // Only for keys sparser than frames: a dense file's spacing is its frame in whole
        // ticks, which a snapped rate would drift from (a BVH's 0.033333 s is not 1/30).
        if (const double rate = rateOnWhichKeysFall(times, ticksPerSecond);
            rate > 0 && rate * ticksPerFrame >= 1.5 * ticksPerSecond)
            ticksPerFrame = ticksPerSecond / rate;
    }
    const double fps = snapFrameRate(ticksPerSecond / ticksPerFrame);
    const double start = times.front(), end = times.back();
    const double frames = std::floor((end - start) / ticksPerFrame + 0.5) + 1;

    Rig rig = buildRig(scene, driven);
    if (rig.skeleton.jointCount() == 0)
        return Result<Motion>::failure(Tr::tr("%1: no skeleton found").arg(name));
    if ((frames - 1) / fps > Motion::kMaxDuration)
        return Result<Motion>::failure(Tr::tr("%1: the animation would last %2 hours")
                                           .arg(name)
                                           .arg((frames - 1) / fps / 3600, 0, 'f', 1));
    if (frames * rig.skeleton.jointCount() > Motion::kMaxSamples)
        return Result<Motion>::failure(
            Tr::tr("%1: %2 frames is more than can be loaded").arg(name).arg(frames));

    const aiMatrix4x4 above = rig.above;
    Motion motion(std::move(rig.skeleton), fps, int(frames));
    for (int j = 0; j < motion.jointCount(); ++j) {
        const auto found = channels.find(rig.nodes[j]);
        if (found == channels.end())
            continue;
        const aiNodeAnim *channel = found->second;
        const QString node = QString::fromUtf8(channel->mNodeName.C_Str());
        const bool steppedMove = stepped.count({node, false}) > 0;
        const bool steppedTurn = stepped.count({node, true}) > 0;
        for (int f = 0; f < motion.frameCount(); ++f) {
            const double time = start + f * ticksPerFrame;
            if (channel->mNumPositionKeys)
                motion.translation(f, j) =
                    rig.parentScale[size_t(j)] *
                    sample(channel->mPositionKeys, channel->mNumPositionKeys, time, steppedMove);
            if (channel->mNumRotationKeys)
                motion.rotation(f, j) =
                    sample(channel->mRotationKeys, channel->mNumRotationKeys, time, steppedTurn);
        }
    }
    applyAbove(motion, above);
    return motion;
}

// A file without animation, in its rest pose: the nodes that meshes use as bones, or, for a
// model without skinning (a rigid-part model), its whole node hierarchy, so that `info` can
// still say what the file holds and whether it is a body.
Result<Motion> restPoseOf(const aiScene *scene, const QString &name)
{
    std::set<const aiNode *> bones;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        for (unsigned b = 0; b < scene->mMeshes[m]->mNumBones; ++b)
            if (const aiNode *node =
                    scene->mRootNode->FindNode(scene->mMeshes[m]->mBones[b]->mName))
                bones.insert(node);
    if (bones.empty()) {
        std::vector<const aiNode *> stack{scene->mRootNode};
        while (!stack.empty()) {
            const aiNode *node = stack.back();
            stack.pop_back();
            if (node->mNumChildren == 0)
                bones.insert(node);
            for (unsigned c = 0; c < node->mNumChildren; ++c)
                stack.push_back(node->mChildren[c]);
        }
    }
    if (bones.size() < 2)
        return Result<Motion>::failure(
            Tr::tr("%1: the file holds neither an animation nor a skeleton").arg(name));
    Rig rig = buildRig(scene, bones);
    const aiMatrix4x4 above = rig.above;
    Motion motion(std::move(rig.skeleton), 30.0, 1);
    applyAbove(motion, above);
    return motion;
}

// Accessors whose type a file garbles make assimp read bytes as floats: NaN and infinity can
// reach the channels (found by fuzz_assimp). A motion with them is refused, not repaired.
Status checkFinite(const Motion &motion, const QString &name)
{
    for (int f = 0; f < motion.frameCount(); ++f)
        for (int j = 0; j < motion.jointCount(); ++j)
            if (!motion.translation(f, j).allFinite() ||
                !motion.rotation(f, j).coeffs().allFinite())
                return Status::failure(
                    Tr::tr("%1: joint \"%2\" has values that are not numbers at frame %3")
                        .arg(name, motion.skeleton().joint(j).name)
                        .arg(f));
    return {};
}

// The file's length unit in metres, where it declares one: glTF is in metres by definition,
// assimp scales Collada to metres, and FBX says how many centimetres its unit is (assimp keeps
// the file's values). 0 where nothing is said.
double fileUnit(const aiScene *scene, const QString &suffix)
{
    if (suffix == u"glb" || suffix == u"gltf" || suffix == u"dae")
        return 1.0;
    if (suffix != u"fbx" || !scene->mMetaData)
        return 0;
    double centimeters = 0;
    float single = 0;
    if (scene->mMetaData->Get("UnitScaleFactor", centimeters) ||
        (scene->mMetaData->Get("UnitScaleFactor", single) && (centimeters = single)))
        return centimeters > 0 && std::isfinite(centimeters) ? centimeters * 0.01 : 0;
    return 0;
}

} // namespace

Result<std::vector<Motion>> AssimpImporter::readFile(const QString &path)
{
    using R = Result<std::vector<Motion>>;
    const QString name = QFileInfo(path).fileName();
    if (!QFileInfo(path).isFile())
        return R::failure(Tr::tr("%1: no such file").arg(path));
    const Result<QJsonObject> gltf = precheckForAssimp(path);
    if (!gltf)
        return R::failure(gltf.error());
    Assimp::Importer importer;
    // Pivot helper nodes ("Hips_$AssimpFbx$_Rotation") would become joints; fold them.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    const aiScene *scene = importer.ReadFile(QFile::encodeName(path).constData(), 0);
    if (!scene || !scene->mRootNode)
        return R::failure(Tr::tr("%1: %2").arg(name, QString::fromUtf8(importer.GetErrorString())));

    const QString suffix = QFileInfo(path).suffix().toLower();
    const KeyTimes keyTimes = suffix == u"fbx" ? KeyTimes::Frames : KeyTimes::Ticks;
    const double metersPerUnit = fileUnit(scene, suffix);
    std::vector<Motion> motions;
    if (scene->mNumAnimations == 0) {
        Result<Motion> rest = restPoseOf(scene, name);
        if (!rest)
            return R::failure(rest.error());
        if (Status finite = checkFinite(*rest, name); !finite)
            return R::failure(finite.error());
        rest->setName(QFileInfo(path).completeBaseName());
        rest->skeleton().setMetersPerUnit(metersPerUnit);
        motions.push_back(std::move(*rest));
        return motions;
    }
    QString firstError;
    for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
        const aiAnimation *animation = scene->mAnimations[a];
        Result<Motion> motion =
            convertAnimation(scene, animation, name, keyTimes, steppedChannels(*gltf, a));
        if (motion)
            if (Status finite = checkFinite(*motion, name); !finite)
                motion = Result<Motion>::failure(finite.error());
        if (!motion) {
            if (firstError.isEmpty())
                firstError = motion.error();
            continue;
        }
        motion->skeleton().setMetersPerUnit(metersPerUnit);
        QString take = QString::fromUtf8(animation->mName.C_Str());
        take.remove(QStringLiteral("AnimStack::"));
        motion->setName(scene->mNumAnimations == 1 || take.isEmpty()
                            ? QFileInfo(path).completeBaseName()
                            : QFileInfo(path).completeBaseName() + u':' + take);
        motions.push_back(std::move(*motion));
    }
    if (motions.empty())
        return R::failure(firstError);
    return motions;
}

} // namespace ms
