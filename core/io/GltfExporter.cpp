#include "io/GltfExporter.h"

#include "io/WholeFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QtEndian>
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

// The extensions named anywhere in `value` (as keys of an "extensions" object).
void collectExtensions(const QJsonValue &value, QSet<QString> &used)
{
    if (value.isArray()) {
        for (const QJsonValue &item : value.toArray())
            collectExtensions(item, used);
    } else if (value.isObject()) {
        const QJsonObject object = value.toObject();
        for (auto it = object.begin(); it != object.end(); ++it) {
            if (it.key() == u"extensions" && it->isObject())
                for (const QString &name : it->toObject().keys())
                    used.insert(name);
            collectExtensions(*it, used);
        }
    }
}

// What assimp writes that the glTF validator warns of and no reader needs: extensions declared
// but never used (FB_ngon_encoding, KHR_materials_volume), and the skinned marker mesh on a
// node below the scene root, whose transform a skinned mesh ignores
// (NODE_SKINNED_MESH_NON_ROOT): it is made a root of the scene instead.
QJsonObject tidied(QJsonObject root)
{
    QJsonObject body = root;
    body.remove(u"extensionsUsed"_qs);
    body.remove(u"extensionsRequired"_qs);
    QSet<QString> used;
    collectExtensions(body, used);
    for (const QString &key : {u"extensionsUsed"_qs, u"extensionsRequired"_qs}) {
        QJsonArray kept;
        for (const QJsonValue &name : root.value(key).toArray())
            if (used.contains(name.toString()))
                kept.append(name);
        if (kept.isEmpty())
            root.remove(key);
        else
            root[key] = kept;
    }
    QJsonArray nodes = root.value(u"nodes").toArray();
    QJsonArray scenes = root.value(u"scenes").toArray();
    QList<int> skinned;
    for (qsizetype i = 0; i < nodes.size(); ++i)
        if (nodes[i].toObject().contains(u"skin"))
            skinned << int(i);
    if (skinned.isEmpty() || scenes.isEmpty())
        return root;
    for (qsizetype i = 0; i < nodes.size(); ++i) {
        QJsonObject node = nodes[i].toObject();
        if (!node.contains(u"children"))
            continue;
        QJsonArray children;
        for (const QJsonValue &child : node.value(u"children").toArray())
            if (!skinned.contains(child.toInt()))
                children.append(child);
        if (children.isEmpty())
            node.remove(u"children"_qs);
        else
            node[u"children"_qs] = children;
        nodes[i] = node;
    }
    for (qsizetype i = 0; i < scenes.size(); ++i) {
        QJsonObject scene = scenes[i].toObject();
        QJsonArray roots = scene.value(u"nodes").toArray();
        for (const int node : skinned)
            if (!roots.contains(node))
                roots.append(node);
        scene[u"nodes"_qs] = roots;
        scenes[i] = scene;
    }
    root[u"nodes"_qs] = nodes;
    root[u"scenes"_qs] = scenes;
    return root;
}

// A binary glTF with its JSON chunk tidied; the binary chunk is kept as it is. Empty when the
// bytes are no GLB.
QByteArray tidiedGlb(const QByteArray &glb)
{
    constexpr quint32 kJsonChunk = 0x4E4F534A; // "JSON", the type of a GLB's first chunk
    auto word = [&glb](qsizetype at) {
        return qFromLittleEndian<quint32>(reinterpret_cast<const uchar *>(glb.constData() + at));
    };
    if (glb.size() < 20 || !glb.startsWith("glTF") || word(4) != 2 || word(16) != kJsonChunk)
        return {};
    const qsizetype jsonLength = word(12);
    if (20 + jsonLength > glb.size())
        return {};
    const QJsonDocument json = QJsonDocument::fromJson(glb.mid(20, jsonLength));
    if (!json.isObject())
        return {};
    QByteArray chunk = QJsonDocument(tidied(json.object())).toJson(QJsonDocument::Compact);
    chunk.append(QByteArray((4 - chunk.size() % 4) % 4, ' '));
    const QByteArray rest = glb.mid(20 + jsonLength);
    QByteArray out(20, '\0');
    auto put = [&out](qsizetype at, quint32 value) {
        qToLittleEndian(value, reinterpret_cast<uchar *>(out.data() + at));
    };
    out.replace(0, 4, "glTF");
    put(4, 2);
    put(8, quint32(20 + chunk.size() + rest.size()));
    put(12, quint32(chunk.size()));
    put(16, kJsonChunk);
    return out + chunk + rest;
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
    if (suffix != u"gltf") {
        const QByteArray glb = tidiedGlb(bytes(blob));
        if (glb.isEmpty())
            return Status::failure(QStringLiteral("%1: %2").arg(
                path, QCoreApplication::translate("GltfExporter", "assimp wrote no binary glTF")));
        return writeWholeFile(path, glb);
    }
    // JSON glTF: its buffer is the next blob, and the JSON names it as assimp's memory file;
    // it is named after the .gltf beside it instead, and both are put in place together.
    if (!blob->next)
        return Status::failure(QStringLiteral("%1: %2").arg(
            path, QCoreApplication::translate("GltfExporter", "assimp gave no buffer to write")));
    QJsonDocument json = QJsonDocument::fromJson(bytes(blob));
    QJsonObject root = tidied(json.object());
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
