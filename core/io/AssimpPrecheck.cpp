#include "io/AssimpPrecheck.h"

#include "io/LibraryPath.h"
#include "io/NestingDepth.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUrl>
#include <QtEndian>

#include <cctype>

namespace ms {

namespace {

struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(AssimpPrecheck)
};

// Far deeper than any skeleton (a few dozen levels, fingers included) and far shallower than
// where assimp's recursion overflows a worker thread's stack (3,000 to 10,000 levels).
constexpr int kDeepestNesting = 512;

Status checkDepth(int depth, const QString &name)
{
    if (depth <= kDeepestNesting)
        return {};
    return Status::failure(Tr::tr("%1: its structure nests more than %L2 levels deep, far deeper "
                                  "than any skeleton; assimp 5.2.5 would crash reading it")
                               .arg(name)
                               .arg(kDeepestNesting));
}

quint32 word(const QByteArray &bytes, qsizetype at)
{
    return qFromLittleEndian<quint32>(bytes.constData() + at);
}

// The GLB's JSON chunk (version 2: the first chunk, type "JSON"), or a message.
Result<QByteArray> glbJson(QFile &file, const QString &name)
{
    using R = Result<QByteArray>;
    const qint64 size = file.size();
    const QByteArray header = file.read(12);
    if (header.size() < 12)
        return R::failure(Tr::tr("%1: the glTF binary header is cut short").arg(name));
    const quint32 version = word(header, 4), length = word(header, 8);
    if (version != 1 && version != 2)
        return R::failure(
            Tr::tr("%1: glTF binary version %2 is not one of 1 and 2").arg(name).arg(version));
    if (length < 12 || length > size)
        return R::failure(Tr::tr("%1: the glTF binary claims %L2 bytes but the file has %L3")
                              .arg(name)
                              .arg(length)
                              .arg(size));
    // Version 1: one content block (its length, then its format); version 2: chunks, each a
    // length and a type before its data.
    QByteArray json;
    qint64 at = 12;
    do {
        file.seek(at);
        const QByteArray chunk = file.read(8);
        if (chunk.size() < 8 || at + 8 > length)
            return R::failure(Tr::tr("%1: a glTF binary chunk header is cut short").arg(name));
        const qint64 chunkLength = word(chunk, 0);
        if (chunkLength > length - at - 8)
            return R::failure(
                Tr::tr("%1: a glTF binary chunk claims %L2 bytes but only %L3 follow it")
                    .arg(name)
                    .arg(chunkLength)
                    .arg(length - at - 8));
        if (version == 2 && at == 12 && chunk.mid(4, 4) == "JSON")
            json = file.read(chunkLength);
        at += 8 + chunkLength;
    } while (version == 2 && at < length);
    return json;
}

Result<QJsonObject> checkJson(const QByteArray &json, const QString &name)
{
    using R = Result<QJsonObject>;
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        return R::failure(Tr::tr("%1: the glTF JSON is not valid at byte %L2: %3")
                              .arg(name)
                              .arg(error.offset)
                              .arg(error.errorString()));
    // Buffers and images are read from beside the file, never from elsewhere on the disk.
    struct Reference
    {
        const char *key;
        const char *refusal;
    };
    static constexpr Reference kReferences[] = {
        {"buffers", QT_TRANSLATE_NOOP("AssimpPrecheck", "%1: buffer %L2 would be read from %3, "
                                                        "outside the file's folder; refused")},
        {"images", QT_TRANSLATE_NOOP("AssimpPrecheck", "%1: image %L2 would be read from %3, "
                                                       "outside the file's folder; refused")}};
    for (const Reference &reference : kReferences) {
        const QJsonArray entries = document.object().value(QLatin1String(reference.key)).toArray();
        for (qsizetype i = 0; i < entries.size(); ++i) {
            const QString uri = entries[i].toObject().value(u"uri").toString();
            if (uri.isEmpty() || uri.startsWith(u"data:"))
                continue;
            const QString file = QUrl::fromPercentEncoding(uri.toUtf8());
            if (!LibraryPath::staysInside(file) || file.contains(u':'))
                return R::failure(Tr::tr(reference.refusal).arg(name).arg(i).arg(file));
        }
    }
    const QJsonArray skins = document.object().value(u"skins").toArray();
    for (qsizetype s = 0; s < skins.size(); ++s)
        if (!skins[s].toObject().contains(u"inverseBindMatrices"))
            return R::failure(
                Tr::tr("%1: skin %2 has no inverse bind matrices, which assimp 5.2.5 cannot "
                       "read; export the file with them (Blender: glTF 2.0 export does)")
                    .arg(name)
                    .arg(s));
    return document.object();
}

// Whether the start of the file is what its suffix says.
Status checkSignature(QFile &file, const QString &suffix, const QString &name)
{
    const QByteArray head = file.peek(64 * 1024);
    auto refuse = [&](const char *what) {
        return Status::failure(
            Tr::tr("%1: this is not %2 (its content does not say so)").arg(name, Tr::tr(what)));
    };
    if (suffix == u"glb" && !head.startsWith("glTF"))
        return refuse(QT_TRANSLATE_NOOP("AssimpPrecheck", "a binary glTF file"));
    if (suffix == u"gltf") {
        qsizetype at = head.startsWith("\xef\xbb\xbf") ? 3 : 0;
        while (at < head.size() && std::isspace(static_cast<unsigned char>(head[at])))
            ++at;
        if (at >= head.size() || head[at] != '{')
            return refuse(QT_TRANSLATE_NOOP("AssimpPrecheck", "a glTF file"));
    }
    if (suffix == u"fbx" && !head.startsWith("Kaydara FBX Binary") && !head.contains("FBX"))
        return refuse(QT_TRANSLATE_NOOP("AssimpPrecheck", "an FBX file"));
    if (suffix == u"dae" && !head.contains("COLLADA"))
        return refuse(QT_TRANSLATE_NOOP("AssimpPrecheck", "a Collada file"));
    return {};
}

} // namespace

Result<QJsonObject> precheckForAssimp(const QString &path)
{
    using R = Result<QJsonObject>;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly) || file.size() == 0)
        return QJsonObject(); // the importer says why it cannot be read
    const QFileInfo info(path);
    const QString name = info.fileName();
    const QString suffix = info.suffix().toLower();
    if (Status signature = checkSignature(file, suffix, name); !signature)
        return R::failure(signature.error());
    if (suffix == u"dae" || suffix == u"fbx") {
        bool cycle = false;
        const int depth = suffix == u"dae" ? NestingDepth::ofCollada(file, kDeepestNesting, &cycle)
                                           : NestingDepth::ofFbx(file, kDeepestNesting);
        if (cycle)
            return R::failure(Tr::tr("%1: its nodes instance one another round a circle; assimp "
                                     "5.2.5 would crash reading it")
                                  .arg(name));
        if (Status nesting = checkDepth(depth, name); !nesting)
            return R::failure(nesting.error());
        return QJsonObject();
    }
    Result<QJsonObject> json = QJsonObject();
    if (suffix == u"glb") {
        Result<QByteArray> bytes = glbJson(file, name);
        if (!bytes)
            return R::failure(bytes.error());
        if (!bytes->isEmpty())
            json = checkJson(*bytes, name);
    } else if (suffix == u"gltf" && file.size() < (qint64(64) << 20)) {
        // A .gltf is JSON text; 64 MB is far beyond any real one (the data lives in buffers).
        json = checkJson(file.readAll(), name);
    }
    if (json)
        if (Status nesting = checkDepth(NestingDepth::ofGltfNodes(*json, kDeepestNesting), name);
            !nesting)
            return R::failure(nesting.error());
    return json;
}

} // namespace ms
