#include "io/MotionFile.h"

#include "io/AsfAmcReader.h"
#include "io/AssimpImporter.h"
#include "io/BvhReader.h"
#include "io/BvhWriter.h"
#include "io/FbxWriter.h"
#include "io/GltfExporter.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace ms {

namespace {
// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(MotionFile)
};
} // namespace

QStringList MotionFile::importSuffixes()
{
    return {u"bvh"_qs, u"fbx"_qs, u"glb"_qs, u"gltf"_qs, u"dae"_qs, u"amc"_qs};
}

QStringList MotionFile::exportSuffixes()
{
    return {u"bvh"_qs, u"fbx"_qs, u"glb"_qs, u"gltf"_qs};
}

bool MotionFile::canImport(const QString &path)
{
    return importSuffixes().contains(QFileInfo(path).suffix().toLower());
}

Result<std::vector<Motion>> MotionFile::load(const QString &path)
{
    return load(path, {});
}

Result<std::vector<Motion>> MotionFile::load(const QString &path, const QByteArray &contents)
{
    using R = Result<std::vector<Motion>>;
    const QFileInfo info(path);
    if (!info.exists())
        return R::failure(Tr::tr("%1: no such file").arg(path));
    if (!info.isFile())
        return R::failure(Tr::tr("%1: not a file").arg(path));
    const QString suffix = info.suffix().toLower();
    auto one = [](Result<Motion> motion) -> R {
        if (!motion)
            return R::failure(motion.error());
        std::vector<Motion> motions;
        motions.push_back(std::move(*motion));
        return motions;
    };
    if (suffix == u"bvh")
        return one(contents.isEmpty() ? BvhReader::readFile(path)
                                      : BvhReader::read(contents, info.fileName()));
    if (suffix == u"amc") {
        const QString asf = findAsfForAmc(path);
        if (asf.isEmpty())
            return R::failure(
                Tr::tr("%1: no .asf skeleton file found beside it").arg(info.fileName()));
        return one(readAsfAmc(asf, path));
    }
    if (suffix == u"asf")
        return R::failure(Tr::tr("%1 is a skeleton without motion: open one of its .amc files")
                              .arg(info.fileName()));
    return AssimpImporter::readFile(path);
}

Result<Motion> MotionFile::loadFirst(const QString &path)
{
    Result<std::vector<Motion>> motions = load(path);
    if (!motions)
        return Result<Motion>::failure(motions.error());
    return std::move(motions->front());
}

Status MotionFile::save(const Motion &motion, const QString &path, const ExportOptions &options,
                        Motion *written)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (exportSuffixes().contains(suffix)) {
        const Result<PreparedMotion> prepared = preparedForExport(motion, options, suffix);
        if (!prepared)
            return Status::failure(
                Tr::tr("%1: %2").arg(QFileInfo(path).fileName(), prepared.error()));
        const Status status =
            suffix == u"bvh" ? BvhWriter::writeFile(prepared->motion, path)
            : suffix == u"fbx"
                ? writeFbx(prepared->motion, path,
                           {prepared->centimetersPerUnit, options.up == ExportOptions::UpAxis::Z})
                : GltfExporter::writeFile(prepared->motion, path);
        if (status && written)
            *written = prepared->motion;
        return status;
    }
    return Status::failure(
        Tr::tr("%1: cannot write .%2 files (use %3)")
            .arg(QFileInfo(path).fileName(), suffix, exportSuffixes().join(QStringLiteral(", "))));
}

} // namespace ms
