#include "database/Catalog.h"

#include "io/LibraryPath.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QUuid>

#include <cmath>
#include <cstring>
#include <type_traits>

namespace ms {

namespace {

constexpr const char *kFormat = "motionsketch-catalog";

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(Catalog)
};

// Blobs of plain values in the machine's byte order, as the catalog has always kept them.
template <class T> QByteArray blobOf(const std::vector<T> &values)
{
    static_assert(std::is_trivially_copyable_v<T>);
    return QByteArray(reinterpret_cast<const char *>(values.data()),
                      qsizetype(values.size() * sizeof(T)));
}

template <class T> std::vector<T> valuesFrom(const QByteArray &blob)
{
    std::vector<T> v(size_t(blob.size()) / sizeof(T));
    if (!v.empty())
        memcpy(v.data(), blob.constData(), v.size() * sizeof(T));
    return v;
}

QByteArray intBlob(const std::vector<int> &values)
{
    return blobOf(std::vector<qint32>(values.begin(), values.end()));
}

std::vector<int> intsFrom(const QByteArray &blob)
{
    const std::vector<qint32> v = valuesFrom<qint32>(blob);
    return {v.begin(), v.end()};
}

// Poses are kept as floats: 45 per keyframe, ample precision for body-height units.
QByteArray poseBlob(const std::vector<StickPose> &poses)
{
    std::vector<float> v;
    v.reserve(poses.size() * kStickJointCount * 3);
    for (const StickPose &pose : poses)
        for (const Eigen::Vector3d &joint : pose)
            for (int axis = 0; axis < 3; ++axis)
                v.push_back(float(joint[axis]));
    return blobOf(v);
}

// Whether a stored row can be believed: a path inside the library, blobs that agree, a frame
// rate, keyframes inside the motion, finite numbers. quick_check passes rows damaged in any of
// these ways (a tampered or half-written catalog), and they gave wrong results for ever.
bool isSound(const Catalog::MotionRecord &r)
{
    const MotionSummary &m = r.summary;
    const size_t n = m.keyframes.size();
    if (!LibraryPath::staysInside(r.path) || m.features.size() != n || m.poses.size() != n ||
        m.headings.size() != n || m.frames <= 0 || !std::isfinite(m.fps) || m.fps <= 0)
        return false;
    for (const float value : m.paths.values())
        if (!std::isfinite(value))
            return false;
    for (size_t k = 0; k < n; ++k) {
        if (m.keyframes[k] < 0 || m.keyframes[k] >= m.frames || !std::isfinite(m.headings[k]))
            return false;
        for (const float value : m.features[k])
            if (!std::isfinite(value))
                return false;
        for (const Eigen::Vector3d &joint : m.poses[k])
            if (!joint.allFinite())
                return false;
    }
    return true;
}

std::vector<StickPose> posesFrom(const QByteArray &blob)
{
    constexpr size_t perPose = kStickJointCount * 3;
    std::vector<float> v = valuesFrom<float>(blob);
    v.resize(v.size() / perPose * perPose);
    std::vector<StickPose> poses(v.size() / perPose);
    for (size_t i = 0; i < poses.size(); ++i)
        for (int j = 0; j < kStickJointCount; ++j)
            poses[i][j] = Eigen::Vector3f(&v[i * perPose + size_t(j) * 3]).cast<double>();
    return poses;
}

} // namespace

Catalog::Catalog() : m_connection(QUuid::createUuid().toString(QUuid::WithoutBraces)) {}

Catalog::~Catalog()
{
    close();
}

bool Catalog::isOpen() const
{
    return QSqlDatabase::contains(m_connection) &&
           QSqlDatabase::database(m_connection, false).isOpen();
}

void Catalog::close()
{
    m_storedVersion = 0;
    if (!QSqlDatabase::contains(m_connection))
        return;
    {
        QSqlDatabase db = QSqlDatabase::database(m_connection, false);
        db.close();
    }
    QSqlDatabase::removeDatabase(m_connection);
}

bool Catalog::isOwn(const QString &path)
{
    const QFileInfo info(path);
    if (!info.exists() || (info.isFile() && info.size() == 0))
        return true;
    if (!info.isFile())
        return false;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly) || file.read(16) != QByteArray("SQLite format 3\0", 16))
        return false;
    // The meta table's row is near the start of a catalog; a fresh one's may still be in the
    // write-ahead log.
    const QByteArray mark(kFormat);
    if (file.seek(0) && file.read(qint64(4) << 20).contains(mark))
        return true;
    QFile wal(path + u"-wal"_qs);
    return wal.open(QIODevice::ReadOnly) && wal.read(qint64(4) << 20).contains(mark);
}

Status Catalog::open(const QString &path)
{
    close();
    const bool existed = QFileInfo(path).exists() && QFileInfo(path).size() > 0;
    if (!isOwn(path))
        return Status::failure(Tr::tr("%1 is not a MotionSketch catalog").arg(path));
    QSqlDatabase db = QSqlDatabase::addDatabase(u"QSQLITE"_qs, m_connection);
    db.setDatabaseName(path);
    if (!db.open())
        return Status::failure(Tr::tr("%1: %2").arg(path, db.lastError().text()));
    QSqlQuery q(db);
    // WAL keeps the last committed batch whatever happens to the process.
    q.exec(u"PRAGMA journal_mode=WAL"_qs);
    q.exec(u"PRAGMA synchronous=NORMAL"_qs);
    q.exec(u"PRAGMA foreign_keys=ON"_qs);
    if (existed) {
        // A foreign or damaged file fails one of these; it is then rebuilt, never trusted.
        if (!q.exec(u"PRAGMA quick_check"_qs) || !q.next() || q.value(0).toString() != u"ok")
            return Status::failure(Tr::tr("%1 is damaged").arg(path));
        // A table dropped leaves a file that passes quick_check and finds nothing.
        QStringList tables;
        for (q.exec(u"SELECT name FROM sqlite_master WHERE type = 'table'"_qs); q.next();)
            tables << q.value(0).toString();
        for (const char *table : {"meta", "files", "motions"})
            if (!tables.contains(QLatin1String(table)))
                return Status::failure(Tr::tr("%1 is damaged").arg(path));
        if (meta(u"format"_qs) != QLatin1String(kFormat))
            return Status::failure(Tr::tr("%1 is not a MotionSketch catalog").arg(path));
        m_storedVersion = meta(u"version"_qs).toInt();
        if (m_storedVersion > kVersion)
            return Status::failure(Tr::tr("%1 was indexed by a newer MotionSketch").arg(path));
        if (m_storedVersion != kVersion)
            return Status::failure(
                Tr::tr("%1 is a catalog of another version: index the folder again").arg(path));
        return {};
    }
    const char *schema[] = {
        "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT)",
        "CREATE TABLE IF NOT EXISTS files(id INTEGER PRIMARY KEY, path TEXT UNIQUE NOT NULL, size "
        "INTEGER, "
        "mtime INTEGER, hash TEXT, error TEXT)",
        "CREATE TABLE IF NOT EXISTS motions(id INTEGER PRIMARY KEY, file_id INTEGER NOT NULL "
        "REFERENCES "
        "files(id) ON DELETE CASCADE, take INTEGER, name TEXT, label TEXT, frames INTEGER, fps "
        "REAL, "
        "signature TEXT, humanoid TEXT, keyframes BLOB, features BLOB, poses BLOB, headings BLOB, "
        "paths BLOB)",
        "CREATE INDEX IF NOT EXISTS motions_file ON motions(file_id)",
    };
    for (const char *statement : schema)
        if (!q.exec(QString::fromLatin1(statement)))
            return Status::failure(Tr::tr("%1: %2").arg(path, q.lastError().text()));
    if (Status s = setMeta(u"format"_qs, QString::fromLatin1(kFormat)); !s)
        return s;
    return setMeta(u"version"_qs, QString::number(kVersion));
}

Status Catalog::recreate(const QString &path)
{
    close();
    for (const QString &suffix : {QString(), u"-wal"_qs, u"-shm"_qs, u"-journal"_qs})
        if (QFile::exists(path + suffix) && !QFile::remove(path + suffix))
            return Status::failure(Tr::tr("cannot replace %1").arg(path + suffix));
    return open(path);
}

QString Catalog::meta(const QString &key) const
{
    QSqlQuery q(QSqlDatabase::database(m_connection, false));
    q.prepare(u"SELECT value FROM meta WHERE key = ?"_qs);
    q.addBindValue(key);
    if (!q.exec() || !q.next())
        return {};
    return q.value(0).toString();
}

Status Catalog::setMeta(const QString &key, const QString &value)
{
    QSqlQuery q(QSqlDatabase::database(m_connection, false));
    q.prepare(u"INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)"_qs);
    q.addBindValue(key);
    q.addBindValue(value);
    if (!q.exec())
        return Status::failure(q.lastError().text());
    return {};
}

QHash<QString, Catalog::FileRecord> Catalog::files() const
{
    QHash<QString, FileRecord> files;
    QSqlQuery q(QSqlDatabase::database(m_connection, false));
    q.setForwardOnly(true);
    q.exec(u"SELECT path, size, mtime, hash, error FROM files"_qs);
    while (q.next())
        files.insert(q.value(0).toString(), {q.value(1).toLongLong(), q.value(2).toLongLong(),
                                             q.value(3).toString(), q.value(4).toString()});
    return files;
}

Status Catalog::removeFile(const QString &path)
{
    QSqlQuery q(QSqlDatabase::database(m_connection, false));
    q.prepare(u"DELETE FROM files WHERE path = ?"_qs);
    q.addBindValue(path);
    if (!q.exec())
        return Status::failure(q.lastError().text());
    return {};
}

Status Catalog::touchFile(const QString &path, qint64 size, qint64 mtime)
{
    QSqlQuery q(QSqlDatabase::database(m_connection, false));
    q.prepare(u"UPDATE files SET size = ?, mtime = ? WHERE path = ?"_qs);
    q.addBindValue(size);
    q.addBindValue(mtime);
    q.addBindValue(path);
    if (!q.exec())
        return Status::failure(q.lastError().text());
    return {};
}

Status Catalog::setLabel(const QString &path, const QString &label)
{
    QSqlQuery q(QSqlDatabase::database(m_connection, false));
    q.prepare(
        u"UPDATE motions SET label = ? WHERE file_id = (SELECT id FROM files WHERE path = ?)"_qs);
    q.addBindValue(label.isEmpty() ? QVariant() : QVariant(label));
    q.addBindValue(path);
    if (!q.exec())
        return Status::failure(q.lastError().text());
    return {};
}

Status Catalog::clearAll()
{
    QSqlQuery q(QSqlDatabase::database(m_connection, false));
    if (!q.exec(u"DELETE FROM motions"_qs) || !q.exec(u"DELETE FROM files"_qs))
        return Status::failure(q.lastError().text());
    return {};
}

Status Catalog::storeFile(const QString &path, const FileRecord &file,
                          const std::vector<MotionRecord> &motions)
{
    if (Status s = removeFile(path); !s)
        return s;
    QSqlDatabase db = QSqlDatabase::database(m_connection, false);
    QSqlQuery q(db);
    q.prepare(u"INSERT INTO files(path, size, mtime, hash, error) VALUES(?, ?, ?, ?, ?)"_qs);
    q.addBindValue(path);
    q.addBindValue(file.size);
    q.addBindValue(file.mtime);
    q.addBindValue(file.hash);
    q.addBindValue(file.error.isEmpty() ? QVariant() : QVariant(file.error));
    if (!q.exec())
        return Status::failure(q.lastError().text());
    const qint64 fileId = q.lastInsertId().toLongLong();
    QSqlQuery m(db);
    m.prepare(u"INSERT INTO motions(file_id, take, name, label, frames, fps, signature, humanoid, "
              u"keyframes, features, poses, headings, paths) "
              "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_qs);
    for (const MotionRecord &r : motions) {
        m.addBindValue(fileId);
        m.addBindValue(r.take);
        m.addBindValue(r.summary.name);
        m.addBindValue(r.label.isEmpty() ? QVariant() : QVariant(r.label));
        m.addBindValue(r.summary.frames);
        m.addBindValue(r.summary.fps);
        m.addBindValue(r.summary.skeletonSignature);
        m.addBindValue(r.summary.humanoidMap.join(u'\t'));
        m.addBindValue(intBlob(r.summary.keyframes));
        m.addBindValue(blobOf(r.summary.features));
        m.addBindValue(poseBlob(r.summary.poses));
        m.addBindValue(blobOf(r.summary.headings));
        m.addBindValue(blobOf(r.summary.paths.values()));
        if (!m.exec())
            return Status::failure(m.lastError().text());
    }
    return {};
}

std::vector<Catalog::MotionRecord> Catalog::motions(QSet<QString> *unsound) const
{
    std::vector<MotionRecord> records;
    QSqlQuery q(QSqlDatabase::database(m_connection, false));
    q.setForwardOnly(true);
    q.exec(
        u"SELECT f.path, m.take, m.name, m.label, m.frames, m.fps, m.signature, m.humanoid, "
        u"m.keyframes, "
        "m.features, m.poses, m.headings, m.paths FROM motions m JOIN files f ON f.id = m.file_id ORDER BY f.path, m.take"_qs);
    while (q.next()) {
        MotionRecord r;
        r.path = q.value(0).toString();
        r.take = q.value(1).toInt();
        r.summary.name = q.value(2).toString();
        r.label = q.value(3).toString();
        r.summary.frames = q.value(4).toInt();
        r.summary.fps = q.value(5).toDouble();
        r.summary.skeletonSignature = q.value(6).toString();
        r.summary.humanoidMap = q.value(7).toString().split(u'\t');
        r.summary.keyframes = intsFrom(q.value(8).toByteArray());
        r.summary.features = valuesFrom<FeatureVector>(q.value(9).toByteArray());
        r.summary.poses = posesFrom(q.value(10).toByteArray());
        r.summary.headings = valuesFrom<float>(q.value(11).toByteArray());
        r.summary.paths = JointPaths::fromValues(valuesFrom<float>(q.value(12).toByteArray()));
        // Skipped rather than misread; the indexer reads such a file again.
        if (!isSound(r)) {
            if (unsound)
                unsound->insert(r.path);
            continue;
        }
        records.push_back(std::move(r));
    }
    // Counts that disagree: a file recorded as read well has at least one motion. Rows deleted
    // behind the indexer's back would otherwise hide the file's motions for good. (Takes may
    // have gaps: a take that is not a body has no row.)
    if (unsound) {
        QSqlQuery orphans(QSqlDatabase::database(m_connection, false));
        orphans.setForwardOnly(true);
        orphans.exec(u"SELECT path FROM files f WHERE error IS NULL AND NOT EXISTS "
                     u"(SELECT 1 FROM motions m WHERE m.file_id = f.id)"_qs);
        while (orphans.next())
            unsound->insert(orphans.value(0).toString());
    }
    return records;
}

bool Catalog::begin()
{
    return QSqlDatabase::database(m_connection, false).transaction();
}

Status Catalog::commit()
{
    QSqlDatabase db = QSqlDatabase::database(m_connection, false);
    if (!db.commit())
        return Status::failure(db.lastError().text());
    return {};
}

} // namespace ms
