#include "io/GltfExporter.h"

#include "io/WholeFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <assimp/Exporter.hpp>
#include <assimp/material.h>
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

// A small triangle at every joint, skinned to that joint. glTF has no skeleton without a skin,
// and a skin needs a mesh: with it Blender, Unity and Unreal import an armature (skeleton)
// with bones rather than loose animated empties.
void addJointMarkers(aiScene &scene, const Motion &motion)
{
    const Skeleton &skeleton = motion.skeleton();
    const int n = skeleton.jointCount();
    std::vector<Eigen::Vector3d> positions(n);
    std::vector<Eigen::Quaterniond> rotations(n);
    for (int j = 0; j < n; ++j) {
        const Joint &joint = skeleton.joint(j);
        positions[j] = joint.parent < 0
                           ? joint.offset
                           : positions[joint.parent] + rotations[joint.parent] * joint.offset;
        rotations[j] =
            joint.parent < 0 ? joint.restRotation : rotations[joint.parent] * joint.restRotation;
    }
    double extent = 0;
    for (int j = 1; j < n; ++j)
        extent = std::max(extent, (positions[j] - positions[0]).norm());
    const double size = std::max(1e-6, 0.01 * extent);

    auto *mesh = new aiMesh;
    mesh->mName = aiString(std::string("JointMarkers"));
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = unsigned(3 * n);
    mesh->mVertices = new aiVector3D[3 * n];
    mesh->mNumFaces = unsigned(n);
    mesh->mFaces = new aiFace[n];
    mesh->mNumBones = unsigned(n);
    mesh->mBones = new aiBone *[n];
    const Eigen::Vector3d corners[3] = {{size, 0, 0}, {-size, 0, size}, {-size, 0, -size}};
    for (int j = 0; j < n; ++j) {
        aiFace &face = mesh->mFaces[j];
        face.mNumIndices = 3;
        face.mIndices = new unsigned[3];
        auto *bone = new aiBone;
        bone->mName = aiString(skeleton.joint(j).name.toStdString());
        // The inverse of the joint's rest transform: it maps the bind pose into the joint's space.
        const Eigen::Quaterniond inverse = rotations[j].conjugate();
        bone->mOffsetMatrix = aiMatrix4x4(aiVector3D(1, 1, 1), toAssimp(inverse),
                                          toAssimp(-(inverse * positions[j])));
        bone->mNumWeights = 3;
        bone->mWeights = new aiVertexWeight[3];
        for (int k = 0; k < 3; ++k) {
            const unsigned v = unsigned(3 * j + k);
            mesh->mVertices[v] = toAssimp(positions[j] + corners[k]);
            face.mIndices[k] = v;
            bone->mWeights[k] = aiVertexWeight(v, 1.0f);
        }
        mesh->mBones[j] = bone;
    }
    scene.mNumMeshes = 1;
    scene.mMeshes = new aiMesh *[1] { mesh };
    scene.mNumMaterials = 1;
    scene.mMaterials = new aiMaterial *[1] { new aiMaterial };

    auto *node = new aiNode("JointMarkers");
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{0};
    node->mParent = scene.mRootNode;
    aiNode **children = new aiNode *[scene.mRootNode->mNumChildren + 1];
    std::copy(scene.mRootNode->mChildren,
              scene.mRootNode->mChildren + scene.mRootNode->mNumChildren, children);
    children[scene.mRootNode->mNumChildren] = node;
    delete[] scene.mRootNode->mChildren;
    scene.mRootNode->mChildren = children;
    ++scene.mRootNode->mNumChildren;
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
    animation->mName =
        aiString(motion.name().isEmpty() ? std::string("Take") : motion.name().toStdString());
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
    scene->mAnimations = new aiAnimation *[1] { animation };
    addJointMarkers(*scene, motion);
    return scene;
}

} // namespace

Status GltfExporter::writeFile(const Motion &motion, const QString &path)
{
    if (motion.jointCount() == 0 || motion.frameCount() == 0)
        return Status::failure(
            QCoreApplication::translate("GltfExporter", "nothing to write: the motion is empty"));
    const QString suffix = QFileInfo(path).suffix().toLower();
    const char *format = suffix == u"gltf" ? "gltf2" : "glb2";
    std::unique_ptr<aiScene> scene = buildScene(motion);

    // Exported to memory and written through QSaveFile, so a failed export never leaves half a
    // file where the user's was, nor writes through a link.
    Assimp::Exporter exporter;
    const aiExportDataBlob *blob = exporter.ExportToBlob(scene.get(), format);
    if (!blob)
        return Status::failure(
            QStringLiteral("%1: %2").arg(path, QString::fromUtf8(exporter.GetErrorString())));
    auto bytes = [](const aiExportDataBlob *b) {
        return QByteArray(static_cast<const char *>(b->data), qsizetype(b->size));
    };
    if (suffix != u"gltf")
        return writeWholeFile(path, bytes(blob));
    // JSON glTF: its buffer is the next blob, and the JSON names it as assimp's memory file;
    // it is named after the .gltf beside it instead, and both are put in place together.
    if (!blob->next)
        return Status::failure(QStringLiteral("%1: %2").arg(
            path, QCoreApplication::translate("GltfExporter", "assimp gave no buffer to write")));
    QJsonDocument json = QJsonDocument::fromJson(bytes(blob));
    QJsonObject root = json.object();
    QJsonArray buffers = root.value(u"buffers").toArray();
    const QString bin = QFileInfo(path).completeBaseName() + u".bin"_qs;
    if (buffers.size() != 1)
        return Status::failure(QStringLiteral("%1: %2").arg(
            path, QCoreApplication::translate("GltfExporter", "assimp gave %1 buffers, not one")
                      .arg(buffers.size())));
    QJsonObject buffer = buffers[0].toObject();
    buffer[u"uri"_qs] = bin;
    buffers[0] = buffer;
    root[u"buffers"_qs] = buffers;
    json.setObject(root);
    return writeWholeFiles({{QFileInfo(path).dir().filePath(bin), bytes(blob->next)},
                            {path, json.toJson(QJsonDocument::Indented)}});
}

} // namespace ms
