// motionsketch-cli as a user and a pipeline script run it: JSON out, one-line errors, exit codes.

#include "TestData.h"
#include "io/BvhWriter.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace ms;

namespace {
struct Run
{
    int status = -1;
    QByteArray out, err;
};

Run cli(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(MOTIONSKETCH_CLI_PATH), args);
    p.waitForFinished(120000);
    Run r;
    r.status = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}
} // namespace

class TestCli : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void infoJson();
    void infoOnRealFiles_data();
    void infoOnRealFiles();
    void convertRoundTrip();
    void userErrors_data();
    void userErrors();

private:
    QTemporaryDir m_dir;
    QString m_walk;
};

void TestCli::initTestCase()
{
    QVERIFY(QFileInfo(QStringLiteral(MOTIONSKETCH_CLI_PATH)).isExecutable());
    m_walk = m_dir.filePath(u"walk.bvh"_qs);
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(45, 30), m_walk).ok());
}

void TestCli::infoJson()
{
    const Run r = cli({u"info"_qs, m_walk, u"--json"_qs});
    QCOMPARE(r.status, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    const QJsonObject m = o[u"motions"_qs].toArray().first().toObject();
    QCOMPARE(m[u"frames"_qs].toInt(), 45);
    QCOMPARE(m[u"fps"_qs].toDouble(), 30.0);
    QCOMPARE(m[u"joints"_qs].toInt(), 19);
    QVERIFY(std::abs(m[u"duration"_qs].toDouble() - 44.0 / 30) < 1e-9);
    const QJsonObject h = m[u"humanoid"_qs].toObject();
    QVERIFY(h[u"ok"_qs].toBool());
    QCOMPARE(h[u"map"_qs].toObject()[u"LeftElbow"_qs].toString(), u"LeftForeArm"_qs);
    // Without --json a person reads it.
    const Run text = cli({u"info"_qs, m_walk});
    QCOMPARE(text.status, 0);
    QVERIFY(text.out.contains("19 joints, 45 frames at 30 fps"));
}

void TestCli::infoOnRealFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("humanoid");
    QTest::newRow("cmu bvh") << u"assimp-samples/01_01.bvh"_qs << true;
    QTest::newRow("amc") << u"cmu-asfamc/subjects/01/01_02.amc"_qs << true;
    QTest::newRow("fbx") << u"assimp-samples/huesitos.fbx"_qs << false;
    QTest::newRow("spider") << u"assimp-samples/spider.fbx"_qs << false;
}

void TestCli::infoOnRealFiles()
{
    QFETCH(QString, file);
    QFETCH(bool, humanoid);
    const QString path = test::dataFile(file);
    MS_REQUIRE_DATA(path);
    const Run r = cli({u"--json"_qs, u"info"_qs, path});
    QCOMPARE(r.status, 0);
    const QJsonObject m =
        QJsonDocument::fromJson(r.out).object()[u"motions"_qs].toArray().first().toObject();
    QVERIFY(m[u"joints"_qs].toInt() > 0);
    const QJsonObject h = m[u"humanoid"_qs].toObject();
    if (humanoid)
        QVERIFY(h[u"ok"_qs].toBool());
    else if (file.contains(u"spider"_qs))
        QVERIFY2(h[u"error"_qs].toString().startsWith(u"not a humanoid"_qs), r.out.constData());
}

void TestCli::convertRoundTrip()
{
    for (const char *suffix : {"fbx", "glb", "bvh"}) {
        const QString out = m_dir.filePath(u"converted."_qs + QString::fromLatin1(suffix));
        const Run r = cli({u"convert"_qs, m_walk, out, u"--json"_qs});
        QVERIFY2(r.status == 0, r.err.constData());
        QCOMPARE(QJsonDocument::fromJson(r.out).object()[u"frames"_qs].toInt(), 45);
        const Run info = cli({u"info"_qs, out, u"--json"_qs});
        QVERIFY2(info.status == 0, info.err.constData());
        const QJsonObject m =
            QJsonDocument::fromJson(info.out).object()[u"motions"_qs].toArray().first().toObject();
        QCOMPARE(m[u"frames"_qs].toInt(), 45);
    }
    const QString resampled = m_dir.filePath(u"60.bvh"_qs);
    QCOMPARE(cli({u"convert"_qs, m_walk, resampled, u"--fps"_qs, u"60"_qs}).status, 0);
    const Run info = cli({u"info"_qs, resampled, u"--json"_qs});
    const QJsonObject m =
        QJsonDocument::fromJson(info.out).object()[u"motions"_qs].toArray().first().toObject();
    QCOMPARE(m[u"frames"_qs].toInt(), 89);
    QCOMPARE(m[u"fps"_qs].toDouble(), 60.0);
}

void TestCli::userErrors_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("no command") << QStringList() << u"usage"_qs;
    QTest::newRow("unknown command") << QStringList{u"fly"_qs} << u"unknown command"_qs;
    QTest::newRow("missing file") << QStringList{u"info"_qs, u"/no/such/file.bvh"_qs}
                                  << u"no such file"_qs;
    QTest::newRow("info without file") << QStringList{u"info"_qs} << u"info takes one FILE"_qs;
    QTest::newRow("bad output format")
        << QStringList{u"convert"_qs, u"in.bvh"_qs, u"out.xyz"_qs} << u"cannot write"_qs;
    QTest::newRow("bad fps") << QStringList{u"convert"_qs, u"a.bvh"_qs, u"b.bvh"_qs, u"--fps"_qs,
                                            u"-3"_qs}
                             << u"--fps"_qs;
    QTest::newRow("unreadable format")
        << QStringList{u"info"_qs, u"/etc/hostname"_qs} << u"hostname"_qs;
}

void TestCli::userErrors()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Run r = cli(args);
    QCOMPARE(r.status, 1);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    QVERIFY(r.out.isEmpty());
    if (!args.isEmpty())
        QCOMPARE(r.err.count('\n'), 1); // one line, for scripts and logs
}

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
