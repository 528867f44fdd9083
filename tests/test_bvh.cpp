// The native BVH reader and writer, against constructed files, hostile files and assimp.

#include "TestData.h"
#include "humanoid/HumanoidMap.h"
#include "io/AssimpImporter.h"
#include "io/BvhReader.h"
#include "io/BvhWriter.h"
#include "motion/ForwardKinematics.h"

#include <QTemporaryDir>
#include <QTest>

using namespace ms;

namespace {
// Also a seed of scripts/fuzz.sh.
const QByteArray kSmall = [] {
    QFile f(QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/small.bvh"));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}();
} // namespace

class TestBvh : public QObject
{
    Q_OBJECT
private slots:
    void readsASmallFile();
    void hostileFilesGiveClearErrors_data();
    void hostileFilesGiveClearErrors();
    void absurdFrameCountAllocatesNothing();
    void writerRoundTrip();
    void writerIsAtomic();
    void cmuTakeMatchesAssimp_data();
    void cmuTakeMatchesAssimp();
    void allBandaiFilesImportAndMapLikeAssimp();
};

void TestBvh::readsASmallFile()
{
    const Result<Motion> m = BvhReader::read(kSmall, u"small.bvh"_qs);
    QVERIFY2(m.ok(), qPrintable(m.error()));
    QCOMPARE(m->jointCount(), 3);
    QCOMPARE(m->frameCount(), 2);
    QCOMPARE(m->fps(), 30.0);
    QVERIFY(m->skeleton().joint(2).endSite);
    QCOMPARE(m->skeleton().joint(2).name, u"Chest_End"_qs);
    const auto p0 = worldPositions(*m, 0), p1 = worldPositions(*m, 1);
    QVERIFY((p0[2] - Eigen::Vector3d(1, 17, 3)).norm() < 1e-9);
    // 90° about z turns the chain from +y to -x.
    QVERIFY((p1[2] - Eigen::Vector3d(-14, 2, 3)).norm() < 1e-9);
}

void TestBvh::hostileFilesGiveClearErrors_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << QByteArray() << u"not a BVH file"_qs;
    QTest::newRow("garbage") << QByteArray("\x01\x02garbage\xff", 11) << u"not a BVH file"_qs;
    QTest::newRow("truncated hierarchy") << kSmall.left(120) << u"ends too early"_qs;
    QTest::newRow("truncated frames")
        << kSmall.left(kSmall.size() - 4) << u"frame 2 of 2: the file ends too early"_qs;
    QByteArray nan = kSmall;
    nan.replace("90 0 0", "nan 0 0");
    QTest::newRow("NaN") << nan << u"not finite"_qs;
    QByteArray zero = kSmall;
    zero.replace("Frames: 2", "Frames: 0");
    QTest::newRow("zero frames") << zero << u"no frames"_qs;
    QByteArray negative = kSmall;
    negative.replace("Frames: 2", "Frames: -5");
    QTest::newRow("negative frames") << negative << u"no frames"_qs;
    QByteArray badChannel = kSmall;
    badChannel.replace("Zrotation Xrotation Yrotation\n    End",
                       "Wrotation Xrotation Yrotation\n    End");
    QTest::newRow("bad channel") << badChannel << u"unknown channel"_qs;
    QByteArray noRootChannels = kSmall;
    noRootChannels.replace(
        "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n", "");
    QTest::newRow("root without channels") << noRootChannels << u"no CHANNELS"_qs;
    QByteArray badTime = kSmall;
    badTime.replace("0.0333333", "0");
    QTest::newRow("zero frame time") << badTime << u"frame time"_qs;
    QByteArray hours = kSmall;
    hours.replace("Frames: 2\nFrame Time: 0.0333333", "Frames: 20000\nFrame Time: 1");
    QTest::newRow("absurd duration") << hours << u"would last"_qs;
    QByteArray word = kSmall;
    word.replace("1 2 3 90", "1 2 x 90");
    QTest::newRow("word in data") << word << u"not a number"_qs;
}

void TestBvh::hostileFilesGiveClearErrors()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, message);
    const Result<Motion> m = BvhReader::read(text, u"bad.bvh"_qs);
    QVERIFY(!m.ok());
    QVERIFY2(m.error().contains(message), qPrintable(m.error()));
    QVERIFY2(m.error().startsWith(u"bad.bvh, line "_qs), qPrintable(m.error()));
}

void TestBvh::absurdFrameCountAllocatesNothing()
{
    QByteArray huge = kSmall;
    huge.replace("Frames: 2", "Frames: 1000000000");
    const Result<Motion> m = BvhReader::read(huge, u"huge.bvh"_qs);
    QVERIFY(!m.ok());
    QVERIFY2(m.error().contains(u"would last"_qs), qPrintable(m.error()));
    // At a frame rate that makes it a plausible length, the file's size gives it away.
    huge.replace("Frames: 1000000000", "Frames: 100000000");
    huge.replace("Frame Time: 0.0333333", "Frame Time: 0.0001");
    const Result<Motion> fast = BvhReader::read(huge, u"huge.bvh"_qs);
    QVERIFY(!fast.ok());
    QVERIFY2(fast.error().contains(u"too short"_qs), qPrintable(fast.error()));
}

void TestBvh::writerRoundTrip()
{
    const Motion walk = test::syntheticWalk(50, 30);
    const QByteArray text = BvhWriter::write(walk);
    const Result<Motion> back = BvhReader::read(text, u"walk.bvh"_qs);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QCOMPARE(back->frameCount(), walk.frameCount());
    QCOMPARE(back->jointCount(), walk.jointCount());
    QCOMPARE(back->fps(), 30.0);
    const double error = test::maxJointError(walk, *back);
    QVERIFY2(error < 1e-9, qPrintable(QString::number(error)));
    // A second generation stays as exact: nothing drifts across repeated round trips.
    const Result<Motion> again = BvhReader::read(BvhWriter::write(*back), u"again.bvh"_qs);
    QVERIFY(again.ok());
    QVERIFY(test::maxJointError(walk, *again) < 1e-9);
}

void TestBvh::writerIsAtomic()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(u"keep.bvh"_qs);
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(5), path).ok());
    const QByteArray before = [&] {
        QFile f(path);
        f.open(QIODevice::ReadOnly);
        return f.readAll();
    }();
    // An empty motion is refused and the file that was there stays as it was.
    QVERIFY(!BvhWriter::writeFile(Motion(), path).ok());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
    QVERIFY(!BvhWriter::writeFile(test::syntheticWalk(5), dir.filePath(u"no/such/folder/x.bvh"_qs))
                 .ok());
}

void TestBvh::cmuTakeMatchesAssimp_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("01_01") << u"assimp-samples/01_01.bvh"_qs;
    QTest::newRow("Boxing_Toes") << u"assimp-samples/Boxing_Toes.bvh"_qs;
}

void TestBvh::cmuTakeMatchesAssimp()
{
    QFETCH(QString, file);
    const QString path = test::dataFile(file);
    MS_REQUIRE_DATA(path);
    const Result<Motion> native = BvhReader::readFile(path);
    QVERIFY2(native.ok(), qPrintable(native.error()));
    const Result<std::vector<Motion>> viaAssimp = AssimpImporter::readFile(path);
    QVERIFY2(viaAssimp.ok(), qPrintable(viaAssimp.error()));
    const Motion &reference = viaAssimp->front();
    QCOMPARE(native->frameCount(), reference.frameCount());
    QCOMPARE(native->fps(), reference.fps());
    int frame = 0;
    QString joint;
    const double error = test::maxJointError(*native, reference, &frame, &joint);
    QVERIFY2(
        error >= 0 && error < 1e-4,
        qPrintable(
            QStringLiteral("%1 of body height at frame %2, %3").arg(error).arg(frame).arg(joint)));
    QVERIFY(HumanoidMap::detect(*native).ok());
}

void TestBvh::allBandaiFilesImportAndMapLikeAssimp()
{
    const QStringList files = test::bandaiFiles();
    if (files.isEmpty())
        QSKIP("Bandai Namco data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    QCOMPARE(files.size(), 3076);
    int compared = 0;
    double worst = 0;
    for (int i = 0; i < files.size(); ++i) {
        const Result<Motion> native = BvhReader::readFile(files[i]);
        QVERIFY2(native.ok(), qPrintable(native.error()));
        const Result<HumanoidMap> map = HumanoidMap::detect(*native);
        QVERIFY2(map.ok(), qPrintable(files[i] + u": "_qs + map.error()));
        QCOMPARE(map->source(), HumanoidMap::Source::Names);
        // Every file against assimp, the reference (the slow part of this test).
        {
            const Result<std::vector<Motion>> reference = AssimpImporter::readFile(files[i]);
            QVERIFY2(reference.ok(), qPrintable(reference.error()));
            const double error = test::maxJointError(*native, reference->front());
            QVERIFY2(error >= 0 && error < 1e-4,
                     qPrintable(files[i] + u": "_qs + QString::number(error)));
            worst = std::max(worst, error);
            ++compared;
        }
    }
    qInfo("3076 files read natively and mapped, %d compared with assimp: worst %.2g of body height",
          compared, worst);
}

QTEST_GUILESS_MAIN(TestBvh)
#include "test_bvh.moc"
