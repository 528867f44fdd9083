#include "database/MotionDatabase.h"

#include "analysis/BodyFrame.h"
#include "database/Catalog.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QStandardPaths>

#include <algorithm>
#include <stdexcept>

namespace ms {

QString MotionDatabase::catalogPathFor(const QString &folder)
{
    const QString absolute = QFileInfo(folder).absoluteFilePath();
    const QFileInfo beside(absolute + u"/.motionsketch"_qs);
    // A system folder is the package manager's: what is written there outlives the package.
    const bool system = absolute.startsWith(u"/usr/"_qs);
    // access(2) asks the kernel, so a read-only mount or share is told apart, and root may
    // write where the permission bits say no.
    const bool writable = !system && (beside.exists() ? beside.isDir() && beside.isWritable()
                                                      : QFileInfo(absolute).isDir() &&
                                                            QFileInfo(absolute).isWritable());
    if (writable)
        return beside.filePath() + u"/catalog.sqlite"_qs;
    // ~/.cache/motionsketch: the organisation and application names Qt's CacheLocation would
    // put in the path are both "MotionSketch".
    QString cache = QStandardPaths::writableLocation(QStandardPaths::GenericCacheLocation);
    cache = (cache.isEmpty() ? QDir::tempPath() : cache) + u"/motionsketch"_qs;
    const QByteArray key =
        QCryptographicHash::hash(absolute.toUtf8(), QCryptographicHash::Sha1).toHex().left(16);
    return cache + u"/catalogs/"_qs + QFileInfo(absolute).fileName() + u'-' +
           QString::fromLatin1(key) + u".sqlite"_qs;
}

Status MotionDatabase::ensureCatalogFolder(const QString &catalogPath)
{
    const QString folder = QFileInfo(catalogPath).absolutePath();
    if (QFileInfo(folder).isDir() || QDir().mkpath(folder))
        return {};
    return Status::failure(
        QCoreApplication::translate("MotionDatabase", "cannot make the folder %1 for the catalog")
            .arg(QDir::toNativeSeparators(folder)));
}

Result<MotionDatabase> MotionDatabase::open(const QString &folder, const QString &catalogPath)
{
    using R = Result<MotionDatabase>;
    const QString path = catalogPath.isEmpty() ? catalogPathFor(folder) : catalogPath;
    if (!QFileInfo::exists(path))
        return R::failure(
            QCoreApplication::translate("MotionDatabase", "%1 is not indexed yet (no %2)")
                .arg(QDir::toNativeSeparators(folder), QDir::toNativeSeparators(path)));
    Catalog catalog;
    if (Status s = catalog.open(path); !s)
        return R::failure(s.error());
    MotionDatabase db;
    db.m_folder = QFileInfo(folder).absoluteFilePath();
    db.m_complete = catalog.meta(u"complete"_qs) == u"1";
    std::vector<Catalog::MotionRecord> records = catalog.motions();
    std::vector<FeatureVector> raw;
    for (Catalog::MotionRecord &r : records) {
        DatabaseMotion m;
        m.path = r.path;
        m.take = r.take;
        m.name = r.summary.name;
        m.label = r.label;
        m.frames = r.summary.frames;
        m.fps = r.summary.fps;
        m.skeletonSignature = r.summary.skeletonSignature;
        m.keyframes = std::move(r.summary.keyframes);
        m.firstKeyframe = int(raw.size());
        raw.insert(raw.end(), r.summary.features.begin(), r.summary.features.end());
        for (const StickPose &pose : r.summary.poses)
            for (const Eigen::Vector3d &joint : pose)
                db.m_poses.insert(db.m_poses.end(),
                                  {float(joint.x()), float(joint.y()), float(joint.z())});
        db.m_headings.insert(db.m_headings.end(), r.summary.headings.begin(),
                             r.summary.headings.end());
        db.m_paths.push_back(std::move(r.summary.paths));
        db.m_motions.push_back(std::move(m));
    }
    // A stopped index run may not have stored the normaliser yet: derive it from what is here.
    const QJsonObject stored =
        QJsonDocument::fromJson(catalog.meta(u"normalizer"_qs).toUtf8()).object();
    if (!FeatureNormalizer::fromJson(stored, db.m_normalizer))
        db.m_normalizer = FeatureNormalizer::fromSamples(raw);
    db.m_features.resize(raw.size() * kFeatureCount);
    for (size_t i = 0; i < raw.size(); ++i) {
        const FeatureVector n = db.m_normalizer.apply(raw[i]);
        std::copy(n.begin(), n.end(), db.m_features.begin() + i * kFeatureCount);
    }
    db.indexKeyframes();
    return db;
}

MotionDatabase MotionDatabase::fromMemory(std::vector<DatabaseMotion> motions,
                                          std::vector<float> features,
                                          const FeatureNormalizer &normalizer)
{
    MotionDatabase db;
    db.m_complete = true;
    int row = 0;
    for (DatabaseMotion &m : motions) {
        m.firstKeyframe = row;
        row += int(m.keyframes.size());
    }
    if (size_t(row) * kFeatureCount != features.size())
        throw std::invalid_argument(
            "MotionDatabase::fromMemory: features do not match the keyframes");
    db.m_paths.resize(motions.size());
    db.m_motions = std::move(motions);
    db.m_features = std::move(features);
    db.m_normalizer = normalizer;
    db.indexKeyframes();
    return db;
}

void MotionDatabase::indexKeyframes()
{
    m_spans.clear();
    m_frames.clear();
    m_spans.reserve(m_motions.size());
    m_frames.reserve(m_features.size() / kFeatureCount);
    for (const DatabaseMotion &m : m_motions) {
        m_spans.push_back({m.firstKeyframe, int(m.keyframes.size()), m.fps});
        m_frames.insert(m_frames.end(), m.keyframes.begin(), m.keyframes.end());
    }
}

StickPose MotionDatabase::keyframePose(int row) const
{
    StickPose pose;
    const float *p = m_poses.data() + size_t(row) * kStickJointCount * 3;
    for (int j = 0; j < kStickJointCount; ++j)
        pose[j] = Eigen::Vector3d(p[3 * j], p[3 * j + 1], p[3 * j + 2]);
    return pose;
}

StickPose MotionDatabase::keyframePose(int row, int referenceRow) const
{
    return turned(keyframePose(row), keyframeHeading(row) - keyframeHeading(referenceRow));
}

int MotionDatabase::motionOfKeyframe(int row) const
{
    const auto after =
        std::upper_bound(m_motions.begin(), m_motions.end(), row,
                         [](int r, const DatabaseMotion &m) { return r < m.firstKeyframe; });
    return int(after - m_motions.begin()) - 1;
}

bool MotionDatabase::holdsFile(const QString &path) const
{
    return std::any_of(m_motions.begin(), m_motions.end(),
                       [&](const DatabaseMotion &m) { return m.path == path; });
}

int MotionDatabase::indexOf(const QString &path, int take) const
{
    for (int i = 0; i < motionCount(); ++i)
        if (m_motions[i].path == path && m_motions[i].take == take)
            return i;
    return -1;
}

} // namespace ms
