#include "io/GltfExporter.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include <memory>

namespace ms {

namespace {

aiVector3D toAssimp(const Eigen::Vector3d &v)
{
    return aiVector3D(ai_real(v.x()), ai_real(v.y()), ai_real(v.z()));
}

aiQuaternion toAssimp(const Eigen::Quaterniond &q)
{
    return aiQuaternion(ai_real(q.w()), ai_real(q.x()), ai_real(q.y()), ai_real(q.z()));
}

std::unique_ptr<aiScene> buildScene(const Motion &motion)
{
    auto scene = std::make_unique<aiScene>();
    const Skeleton &skeleton = motion.skeleton();
    const int n = skeleton.jointCount();

    // A scene root above the skeleton so that the skeleton's root can carry the animation.
    scene->mRootNode = new aiNode("Scene");
    std::vector<aiNode *> nodes(n);
    std::vector<std::vector<aiNode *>> children(n + 1);
    for (int j = 0; j < n; ++j) {
        const Joint &joint = skeleton.joint(j);
        nodes[j] = new aiNode(joint.name.toStdString());
        nodes[j]->mTransformation =
            aiMatrix4x4(aiVector3D(1, 1, 1), toAssimp(joint.restRotation), toAssimp(joint.offset));
        children[joint.parent + 1].push_back(nodes[j]);
    }
    auto attach = [&](aiNode *parent, std::vector<aiNode *> &list) {
        if (list.empty())
            return;
        parent->mNumChildren = unsigned(list.size());
        parent->mChildren = new aiNode *[list.size()];
        for (size_t i = 0; i < list.size(); ++i) {
            parent->mChildren[i] = list[i];
            list[i]->mParent = parent;
        }
    };
    attach(scene->mRootNode, children[0]);
    for (int j = 0; j < n; ++j)
        attach(nodes[j], children[j + 1]);

    auto *animation = new aiAnimation;
    animation->mName = aiString(motion.name().isEmpty() ? std::string("Take") : motion.name().toStdString());
    animation->mTicksPerSecond = motion.fps();
    animation->mDuration = std::max(0, motion.frameCount() - 1);
    std::vector<aiNodeAnim *> channels;
    for (int j = 0; j < n; ++j) {
        if (skeleton.joint(j).endSite)
            continue;
        auto *channel = new aiNodeAnim;
        channel->mNodeName = aiString(skeleton.joint(j).name.toStdString());
        const bool moves = j == 0 || motion.hasAnimatedTranslation(j);
        const int positions = moves ? motion.frameCount() : 1;
        channel->mNumPositionKeys = unsigned(positions);
        channel->mPositionKeys = new aiVectorKey[positions];
        for (int f = 0; f < positions; ++f)
            channel->mPositionKeys[f] = aiVectorKey(f, toAssimp(motion.translation(f, j)));
        channel->mNumRotationKeys = unsigned(motion.frameCount());
        channel->mRotationKeys = new aiQuatKey[motion.frameCount()];
        for (int f = 0; f < motion.frameCount(); ++f)
            channel->mRotationKeys[f] = aiQuatKey(f, toAssimp(motion.rotation(f, j)));
        channel->mNumScalingKeys = 1;
        channel->mScalingKeys = new aiVectorKey[1];
        channel->mScalingKeys[0] = aiVectorKey(0, aiVector3D(1, 1, 1));
        channels.push_back(channel);
    }
    animation->mNumChannels = unsigned(channels.size());
    animation->mChannels = new aiNodeAnim *[channels.size()];
    std::copy(channels.begin(), channels.end(), animation->mChannels);
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation *[1]{animation};
    // A skeleton-only scene has no meshes; the flag keeps assimp's validation from refusing it.
    scene->mFlags |= AI_SCENE_FLAGS_INCOMPLETE;
    return scene;
}

} // namespace

Status GltfExporter::writeFile(const Motion &motion, const QString &path)
{
    if (motion.jointCount() == 0 || motion.frameCount() == 0)
        return Status::failure(QCoreApplication::translate("GltfExporter", "nothing to write: the motion is empty"));
    const QString suffix = QFileInfo(path).suffix().toLower();
    const char *format = suffix == u"gltf" ? "gltf2" : "glb2";
    std::unique_ptr<aiScene> scene = buildScene(motion);

    Assimp::Exporter exporter;
    if (suffix == u"gltf") {
        // JSON glTF comes with a separate .bin buffer that assimp names and writes itself.
        if (exporter.Export(scene.get(), format, QFile::encodeName(path).toStdString()) != AI_SUCCESS)
            return Status::failure(QStringLiteral("%1: %2").arg(path, QString::fromUtf8(exporter.GetErrorString())));
        return {};
    }
    // One binary blob: written through QSaveFile, so a failed export never leaves half a file
    // where the user's was.
    const aiExportDataBlob *blob = exporter.ExportToBlob(scene.get(), format);
    if (!blob)
        return Status::failure(QStringLiteral("%1: %2").arg(path, QString::fromUtf8(exporter.GetErrorString())));
    QSaveFile target(path);
    if (!target.open(QIODevice::WriteOnly))
        return Status::failure(QStringLiteral("%1: %2").arg(path, target.errorString()));
    target.write(static_cast<const char *>(blob->data), qint64(blob->size));
    if (!target.commit())
        return Status::failure(QStringLiteral("%1: %2").arg(path, target.errorString()));
    return {};
}

} // namespace ms
