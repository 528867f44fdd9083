#include "project/ProjectRecovery.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUuid>

#include <algorithm>

namespace ms {

namespace {

const QString kFormatTag = u"motionsketch-recovery"_qs;
const QString kSuffix = u".msrecovery"_qs;
constexpr int kVersion = 1;
// A project file and its few lines of bookkeeping.
constexpr qint64 kMaxBytes = ProjectFile::kMaxBytes + 1024 * 1024;

// Tr::tr, not a free Tr::tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(ProjectRecovery)
};

QString lockPathFor(const QString &recoveryFile)
{
    return recoveryFile.chopped(kSuffix.size()) + u".lock"_qs;
}

// QSaveFile writes next to its target (where O_TMPFILE is missing) under the target's name
// and a suffix; a session killed mid-write leaves that behind.
void removeLeftovers(const QString &recoveryFile)
{
    const QFileInfo info(recoveryFile);
    QDir dir = info.absoluteDir();
    for (const QString &name : dir.entryList({info.fileName() + u".*"_qs}, QDir::Files))
        dir.remove(name);
}

Result<QJsonObject> readRecoveryDocument(const QString &file)
{
    using R = Result<QJsonObject>;
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        return R::failure(Tr::tr("%1: %2").arg(file, f.errorString()));
    Result<QJsonObject> root = ProjectFile::parseDocument(f.read(kMaxBytes + 1), kMaxBytes);
    if (!root)
        return R::failure(Tr::tr("%1: %2").arg(QFileInfo(file).fileName(), root.error()));
    if (root->value(u"format"_qs).toString() != kFormatTag ||
        root->value(u"version"_qs).toInt() != kVersion)
        return R::failure(
            Tr::tr("%1: not a recovery file this program reads").arg(QFileInfo(file).fileName()));
    return root;
}

} // namespace

ProjectRecovery::ProjectRecovery(const QString &folder)
    : m_folder(folder.isEmpty() ? defaultFolder() : folder)
{
    // The PID makes a left-behind file easy to place; the random part keeps two projects open
    // in one session apart.
    m_file = QDir(m_folder).filePath(u"%1-%2"_qs.arg(QCoreApplication::applicationPid())
                                         .arg(QUuid::createUuid().toString(QUuid::Id128).left(12)) +
                                     kSuffix);
}

ProjectRecovery::~ProjectRecovery()
{
    discard();
}

QString ProjectRecovery::defaultFolder()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + u"/recovery"_qs;
}

bool ProjectRecovery::needsAutosave(const Project &project) const
{
    if (!project.isModified())
        return m_written;
    return !m_written || project.revision() != m_autosaved;
}

QByteArray ProjectRecovery::toJson(const Project &project, qint64 pid, const QDateTime &savedAt)
{
    const QJsonObject header{{u"format"_qs, kFormatTag},
                             {u"version"_qs, kVersion},
                             {u"pid"_qs, pid},
                             {u"saved_at"_qs, savedAt.toUTC().toString(Qt::ISODateWithMs)},
                             {u"revision"_qs, QString::number(project.revision())},
                             {u"project_path"_qs, project.filePath()}};
    QByteArray out = QJsonDocument(header).toJson(QJsonDocument::Compact);
    out.chop(1); // the closing brace; the project follows as the last member
    out.append(",\n\"project\": ");
    out.append(ProjectFile::toJson(project, project.filePath()).trimmed());
    out.append("}\n");
    return out;
}

Status ProjectRecovery::autosave(const Project &project)
{
    if (!needsAutosave(project))
        return {};
    if (!project.isModified()) {
        // Saved since the last autosave: the project file is the newest state.
        discard();
        return {};
    }
    if (!m_lock) {
        if (!QDir().mkpath(m_folder))
            return Status::failure(Tr::tr("cannot create the recovery folder %1").arg(m_folder));
        auto lock = std::make_unique<QLockFile>(lockPathFor(m_file));
        // Only a dead owner makes a lock stale, never its age: an app left open for a week
        // still owns its file.
        lock->setStaleLockTime(0);
        if (!lock->tryLock(0))
            return Status::failure(Tr::tr("cannot lock the recovery file %1 (error %2)")
                                       .arg(m_file)
                                       .arg(lock->error()));
        m_lock = std::move(lock);
    }
    QSaveFile file(m_file);
    if (!file.open(QIODevice::WriteOnly))
        return Status::failure(Tr::tr("%1: %2").arg(m_file, file.errorString()));
    file.write(
        toJson(project, QCoreApplication::applicationPid(), QDateTime::currentDateTimeUtc()));
    if (!file.commit())
        return Status::failure(Tr::tr("%1: %2").arg(m_file, file.errorString()));
    m_written = true;
    m_autosaved = project.revision();
    return {};
}

void ProjectRecovery::discard()
{
    if (m_written || QFileInfo::exists(m_file))
        QFile::remove(m_file);
    removeLeftovers(m_file);
    m_written = false;
    m_lock.reset(); // unlocks and removes the lock file
}

std::vector<RecoveryEntry> ProjectRecovery::pendingRecoveries(const QString &folder)
{
    const QDir dir(folder.isEmpty() ? defaultFolder() : folder);
    std::vector<RecoveryEntry> entries;
    for (const QString &name : dir.entryList({u"*"_qs + kSuffix}, QDir::Files)) {
        const QString file = dir.filePath(name);
        // Taking the lock succeeds only when no live session holds it: QLockFile removes a lock
        // whose owner PID is gone, and its flock keeps a live owner's lock from being removed.
        QLockFile lock(lockPathFor(file));
        lock.setStaleLockTime(0);
        if (!lock.tryLock(0))
            continue;
        RecoveryEntry entry;
        entry.file = file;
        const Result<QJsonObject> root = readRecoveryDocument(file);
        if (root) {
            entry.projectPath = root->value(u"project_path"_qs).toString();
            entry.savedAt =
                QDateTime::fromString(root->value(u"saved_at"_qs).toString(), Qt::ISODateWithMs);
            entry.pid = root->value(u"pid"_qs).toInteger();
            entry.revision = root->value(u"revision"_qs).toString().toULongLong();
        } else {
            entry.problem = root.error();
            entry.savedAt = QFileInfo(file).lastModified();
        }
        entries.push_back(std::move(entry));
    }
    // A session killed between taking its lock and its first write leaves a lock alone; taking
    // and dropping it removes it.
    for (const QString &name : dir.entryList({u"*.lock"_qs}, QDir::Files)) {
        const QString file = dir.filePath(name);
        if (QFileInfo::exists(file.chopped(5) + kSuffix))
            continue;
        QLockFile orphan(file);
        orphan.setStaleLockTime(0);
        (void)orphan.tryLock(0);
    }
    std::sort(entries.begin(), entries.end(),
              [](const RecoveryEntry &a, const RecoveryEntry &b) { return a.savedAt > b.savedAt; });
    return entries;
}

Result<OpenedProject> ProjectRecovery::restore(const RecoveryEntry &entry, ClipLoader loader)
{
    using R = Result<OpenedProject>;
    const Result<QJsonObject> root = readRecoveryDocument(entry.file);
    if (!root)
        return R::failure(root.error());
    const QString projectPath = root->value(u"project_path"_qs).toString();
    Result<OpenedProject> opened = ProjectFile::fromJson(root->value(u"project"_qs).toObject(),
                                                         projectPath, std::move(loader));
    if (!opened)
        return R::failure(Tr::tr("%1: %2").arg(QFileInfo(entry.file).fileName(), opened.error()));
    opened->project.markModified();
    return opened;
}

void ProjectRecovery::discard(const RecoveryEntry &entry)
{
    QLockFile lock(lockPathFor(entry.file));
    lock.setStaleLockTime(0);
    // A session that is running again under the same name (it never is, names are random)
    // keeps its file.
    if (!lock.tryLock(0))
        return;
    QFile::remove(entry.file);
    removeLeftovers(entry.file);
}

} // namespace ms
