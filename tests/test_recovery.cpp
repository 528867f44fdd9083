// Autosave and crash recovery (issue 9, part 4): autosaves only when the project changed, a
// running session's file is never offered, a clean close leaves nothing, and the kill test: a
// child process autosaving in a loop is SIGKILLed at random moments, and every time the next
// start finds its file and restores exactly the last autosave the child completed.

#include "ProjectSamples.h"
#include "project/ProjectFile.h"
#include "project/ProjectRecovery.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <random>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace ms;

namespace {

const QString kChild = QStringLiteral(AUTOSAVE_CHILD_PATH);

QStringList filesIn(const QString &folder)
{
    return QDir(folder).entryList(QDir::Files | QDir::Hidden);
}

struct ChildReport
{
    QString recoveryFile;
    int lastStep = 0;
    quint64 lastRevision = 0;
    bool writing = false; // the last line: an autosave begun and not reported
};

ChildReport readReport(const QByteArray &out)
{
    ChildReport report;
    for (const QByteArray &line : out.split('\n')) {
        const QList<QByteArray> words = line.split(' ');
        if (words.size() == 2 && words[0] == "recovery")
            report.recoveryFile = QString::fromLocal8Bit(words[1]);
        else if (words.size() == 3 && words[0] == "saved") {
            report.lastStep = words[1].toInt();
            report.lastRevision = words[2].toULongLong();
            report.writing = false;
        } else if (words.size() == 2 && words[0] == "writing")
            report.writing = true;
    }
    return report;
}

} // namespace

class TestRecovery : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void autosavesOnlyChanges();
    void restoreEqualsTheAutosave();
    void aCleanCloseLeavesNothing();
    void twoProjectsTwoFiles();
    void problemsAreReported();
    void orphanLocksAreCleared();
    void aChildThatExitsCleanlyLeavesNothing();
    void killAndRestore();

private:
    QTemporaryDir m_dir;
    QString m_database, m_projectPath;
};

void TestRecovery::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_database = m_dir.filePath(u"mocap"_qs);
    QVERIFY(QDir().mkpath(m_database));
    m_projectPath = m_dir.filePath(u"story.msproj"_qs);
    QVERIFY(QFileInfo(kChild).isExecutable());
    // The default folder is per user; the tests keep to their own.
    QVERIFY(ProjectRecovery::defaultFolder().endsWith(u"/recovery"_qs));
}

void TestRecovery::autosavesOnlyChanges()
{
    QTemporaryDir folder;
    ProjectRecovery recovery(folder.path());
    Project project = test::sampleProject(m_database, m_projectPath);
    QVERIFY(!project.isModified());
    // Just opened: the project file is the newest state, nothing to write.
    QVERIFY(!recovery.needsAutosave(project));
    QVERIFY(recovery.autosave(project).ok());
    QVERIFY(filesIn(folder.path()).isEmpty());

    test::mutateProject(project, 1);
    QVERIFY(recovery.needsAutosave(project));
    const Status saved = recovery.autosave(project);
    QVERIFY2(saved.ok(), qPrintable(saved.error()));
    QVERIFY(QFileInfo::exists(recovery.recoveryFile()));
    QVERIFY(recovery.recoveryFile().startsWith(folder.path() + u'/'));
    QCOMPARE(recovery.autosavedRevision(), project.revision());
    // The lock beside it marks the file as a live session's.
    QCOMPARE(filesIn(folder.path()).size(), 2);
    QVERIFY(!recovery.needsAutosave(project));
    const QDateTime written = QFileInfo(recovery.recoveryFile()).lastModified();
    QThread::msleep(20);
    QVERIFY(recovery.autosave(project).ok());
    QCOMPARE(QFileInfo(recovery.recoveryFile()).lastModified(), written);

    // A live session's file is not a crashed one's.
    QVERIFY(ProjectRecovery::pendingRecoveries(folder.path()).empty());

    // Saved: the recovery file goes at the next autosave.
    project.markSaved(m_projectPath);
    QVERIFY(recovery.needsAutosave(project));
    QVERIFY(recovery.autosave(project).ok());
    QVERIFY(filesIn(folder.path()).isEmpty());
}

void TestRecovery::restoreEqualsTheAutosave()
{
    QTemporaryDir folder;
    ProjectRecovery recovery(folder.path());
    Project project = test::sampleProject(m_database, m_projectPath);
    for (int step = 1; step <= 3; ++step)
        test::mutateProject(project, step);
    QVERIFY(recovery.autosave(project).ok());
    RecoveryEntry entry;
    entry.file = recovery.recoveryFile();
    const Result<OpenedProject> restored = ProjectRecovery::restore(entry);
    QVERIFY2(restored.ok(), qPrintable(restored.error()));
    const QString difference = test::projectDifference(project, restored->project);
    QVERIFY2(difference.isEmpty(), qPrintable(difference));
    QCOMPARE(ProjectFile::toJson(restored->project, m_projectPath),
             ProjectFile::toJson(project, m_projectPath));
    // It is the original project's, and newer than its file.
    QCOMPARE(restored->project.filePath(), QFileInfo(m_projectPath).absoluteFilePath());
    QVERIFY(restored->project.isModified());
    QVERIFY(restored->missingDatabase.isEmpty());

    // A project never saved keeps its database by absolute path.
    Project untitled = test::sampleProject(m_database, QString());
    test::mutateProject(untitled, 1);
    ProjectRecovery other(folder.path());
    QVERIFY(other.autosave(untitled).ok());
    entry.file = other.recoveryFile();
    const Result<OpenedProject> back = ProjectRecovery::restore(entry);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QVERIFY(back->project.filePath().isEmpty());
    QCOMPARE(back->project.databaseFolder(), QFileInfo(m_database).absoluteFilePath());
}

void TestRecovery::aCleanCloseLeavesNothing()
{
    QTemporaryDir folder;
    {
        ProjectRecovery recovery(folder.path());
        Project project = test::sampleProject(m_database, m_projectPath);
        test::mutateProject(project, 1);
        QVERIFY(recovery.autosave(project).ok());
        QCOMPARE(filesIn(folder.path()).size(), 2);
        recovery.discard();
        QVERIFY(filesIn(folder.path()).isEmpty());
        test::mutateProject(project, 2);
        QVERIFY(recovery.autosave(project).ok());
        QCOMPARE(filesIn(folder.path()).size(), 2);
    }
    QVERIFY2(filesIn(folder.path()).isEmpty(), qPrintable(filesIn(folder.path()).join(u' ')));
}

void TestRecovery::twoProjectsTwoFiles()
{
    QTemporaryDir folder;
    ProjectRecovery a(folder.path()), b(folder.path());
    QVERIFY(a.recoveryFile() != b.recoveryFile());
    Project p = test::sampleProject(m_database, m_projectPath);
    Project q = test::sampleProject(m_database, m_dir.filePath(u"other.msproj"_qs));
    test::mutateProject(p, 1);
    test::mutateProject(q, 2);
    QVERIFY(a.autosave(p).ok());
    QVERIFY(b.autosave(q).ok());
    QCOMPARE(filesIn(folder.path()).size(), 4);
    QVERIFY(ProjectRecovery::pendingRecoveries(folder.path()).empty());
}

void TestRecovery::problemsAreReported()
{
    QTemporaryDir folder;
    // A folder that cannot be made (a file is in the way).
    QFile blocker(folder.filePath(u"blocked"_qs));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    ProjectRecovery nowhere(folder.filePath(u"blocked/recovery"_qs));
    Project project = test::sampleProject(m_database, m_projectPath);
    test::mutateProject(project, 1);
    const Status failed = nowhere.autosave(project);
    QVERIFY(!failed.ok());
    QVERIFY2(failed.error().contains(u"blocked"_qs), qPrintable(failed.error()));

    // A recovery file that is not one is listed with its problem, and not restored.
    QFile garbage(folder.filePath(u"1-abc.msrecovery"_qs));
    QVERIFY(garbage.open(QIODevice::WriteOnly));
    garbage.write("{\"format\": \"motionsketch-recovery\", \"version\": 1, \"project\": {");
    garbage.close();
    const std::vector<RecoveryEntry> entries = ProjectRecovery::pendingRecoveries(folder.path());
    QCOMPARE(entries.size(), size_t(1));
    QVERIFY2(entries[0].problem.contains(u"not JSON"_qs), qPrintable(entries[0].problem));
    const Result<OpenedProject> broken = ProjectRecovery::restore(entries[0]);
    QVERIFY(!broken.ok());
    QVERIFY2(broken.error().startsWith(u"1-abc.msrecovery: "_qs), qPrintable(broken.error()));
    ProjectRecovery::discard(entries[0]);
    QVERIFY(ProjectRecovery::pendingRecoveries(folder.path()).empty());
}

// A session killed after taking its lock and before its first write leaves only the lock.
void TestRecovery::orphanLocksAreCleared()
{
    QTemporaryDir folder;
    const QString lockPath = folder.filePath(u"4242-0123456789ab.lock"_qs);
    const pid_t pid = fork();
    if (pid == 0) {
        QLockFile lock(lockPath);
        _exit(lock.tryLock(0) ? 0 : 1); // no destructor: the lock stays, as after a kill
    }
    int status = 0;
    QCOMPARE(waitpid(pid, &status, 0), pid);
    QCOMPARE(WEXITSTATUS(status), 0);
    QVERIFY(QFileInfo::exists(lockPath));
    // A live session's lock alone (between its lock and its first write) stays.
    QLockFile live(folder.filePath(u"1-live.lock"_qs));
    QVERIFY(live.tryLock(0));
    QVERIFY(ProjectRecovery::pendingRecoveries(folder.path()).empty());
    QCOMPARE(filesIn(folder.path()), QStringList{u"1-live.lock"_qs});
}

void TestRecovery::aChildThatExitsCleanlyLeavesNothing()
{
    QTemporaryDir folder;
    QProcess child;
    child.start(kChild, {folder.path(), m_database, m_projectPath, u"5"_qs});
    QVERIFY(child.waitForFinished(30000));
    QCOMPARE(child.exitStatus(), QProcess::NormalExit);
    QVERIFY2(child.exitCode() == 0, child.readAllStandardError().constData());
    QCOMPARE(readReport(child.readAllStandardOutput()).lastStep, 5);
    QVERIFY2(filesIn(folder.path()).isEmpty(), qPrintable(filesIn(folder.path()).join(u' ')));
}

void TestRecovery::killAndRestore()
{
    constexpr int kRounds = 20;
    std::mt19937 random(20240917);
    int lastReported = 0, completedUnreported = 0, midWrite = 0, leftovers = 0;
    qint64 steps = 0, largestFile = 0;
    double childMs = 0;
    for (int round = 0; round < kRounds; ++round) {
        QTemporaryDir folder;
        QProcess child;
        child.start(kChild, {folder.path(), m_database, m_projectPath});
        QVERIFY(child.waitForStarted());
        // Killed once it is autosaving, at a moment of no relation to its loop.
        QByteArray out;
        while (!out.contains("saved")) {
            QVERIFY(child.waitForReadyRead(30000));
            out += child.readAllStandardOutput();
        }
        QElapsedTimer running;
        running.start();
        QThread::msleep(std::uniform_int_distribution<int>(0, 600)(random));
        // While it lives, its file is not taken for a crashed session's.
        QVERIFY(ProjectRecovery::pendingRecoveries(folder.path()).empty());
        QThread::usleep(std::uniform_int_distribution<int>(0, 5000)(random));
        const qint64 pid = child.processId();
        QCOMPARE(::kill(pid_t(pid), SIGKILL), 0);
        QVERIFY(child.waitForFinished(30000));
        childMs += double(running.elapsed());
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        // What the pipe held when it died: every report up to the kill.
        const ChildReport report = readReport(out + child.readAllStandardOutput());
        QVERIFY(report.lastStep >= 1);
        QCOMPARE(report.recoveryFile,
                 QDir(folder.path()).filePath(QFileInfo(report.recoveryFile).fileName()));

        for (const QString &name : filesIn(folder.path()))
            if (!name.endsWith(u".msrecovery"_qs) && !name.endsWith(u".lock"_qs))
                ++leftovers; // a QSaveFile temporary: the kill hit an autosave mid-write

        const std::vector<RecoveryEntry> entries =
            ProjectRecovery::pendingRecoveries(folder.path());
        QCOMPARE(entries.size(), size_t(1));
        const RecoveryEntry &entry = entries[0];
        QVERIFY2(entry.problem.isEmpty(), qPrintable(entry.problem));
        QCOMPARE(entry.file, report.recoveryFile);
        QCOMPARE(entry.pid, pid);
        QCOMPARE(entry.projectPath, QFileInfo(m_projectPath).absoluteFilePath());
        QVERIFY(std::abs(entry.savedAt.secsTo(QDateTime::currentDateTimeUtc())) < 60);
        largestFile = std::max(largestFile, QFileInfo(entry.file).size());

        const Result<OpenedProject> restored = ProjectRecovery::restore(entry);
        QVERIFY2(restored.ok(), qPrintable(restored.error()));
        // The last autosave the child reported, or the one after it when the kill came
        // between its completion and the report.
        QVERIFY2(entry.revision == report.lastRevision || entry.revision > report.lastRevision,
                 qPrintable(u"%1 against %2"_qs.arg(entry.revision).arg(report.lastRevision)));
        const int step =
            entry.revision == report.lastRevision ? report.lastStep : report.lastStep + 1;
        (entry.revision == report.lastRevision ? lastReported : completedUnreported)++;
        // Killed after "writing" and restored to the autosave before: the kill hit the write.
        midWrite += report.writing && entry.revision == report.lastRevision;
        Project expected = test::sampleProject(m_database, m_projectPath);
        for (int s = 1; s <= step; ++s)
            test::mutateProject(expected, s);
        // The child counts revisions as this process does: the same edits, the same number.
        QCOMPARE(expected.revision(), entry.revision);
        const QString difference = test::projectDifference(expected, restored->project);
        QVERIFY2(difference.isEmpty(),
                 qPrintable(u"round %1, step %2: %3"_qs.arg(round).arg(step).arg(difference)));
        QCOMPARE(ProjectFile::toJson(restored->project, m_projectPath),
                 ProjectFile::toJson(expected, m_projectPath));
        steps += report.lastStep;

        ProjectRecovery::discard(entry);
        QVERIFY2(filesIn(folder.path()).isEmpty(), qPrintable(filesIn(folder.path()).join(u' ')));
    }
    qInfo("%d kills: restored the last reported autosave %d times (%d of them killed mid-write), "
          "a completed but unreported one %d times; %d kills left a half-written temporary; %.0f "
          "autosaves per second, recovery files up to %lld KB",
          kRounds, lastReported, midWrite, completedUnreported, leftovers, steps / (childMs / 1000),
          largestFile / 1024);
}

QTEST_GUILESS_MAIN(TestRecovery)
#include "test_recovery.moc"
