// The native ASF/AMC reader, against the same CMU captures converted to BVH.

#include "TestData.h"
#include "humanoid/HumanoidMap.h"
#include "io/AsfAmcReader.h"
#include "io/BvhReader.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"

#include <QDirIterator>
#include <QTemporaryDir>
#include <QTest>

#include <Eigen/Geometry>

using namespace ms;

class TestAsfAmc : public QObject
{
    Q_OBJECT
private slots:
    void allCmuSubjectsImport();
    void sameCaptureAsBvh_data();
    void sameCaptureAsBvh();
    void findsTheSkeletonFile();
    void hostileFiles_data();
    void hostileFiles();
};

void TestAsfAmc::allCmuSubjectsImport()
{
    const QString folder = test::dataFile(u"cmu-asfamc/subjects"_qs);
    MS_REQUIRE_DATA(folder);
    QDirIterator it(folder, {u"*.amc"_qs}, QDir::Files, QDirIterator::Subdirectories);
    int count = 0;
    while (it.hasNext()) {
        const QString path = it.next();
        const Result<Motion> m = MotionFile::loadFirst(path);
        QVERIFY2(m.ok(), qPrintable(m.error()));
        QVERIFY(m->frameCount() > 10);
        QCOMPARE(m->fps(), 120.0);
        const Result<HumanoidMap> map = HumanoidMap::detect(*m);
        QVERIFY2(map.ok(), qPrintable(path + u": "_qs + map.error()));
        QCOMPARE(map->source(), HumanoidMap::Source::Names);
        ++count;
    }
    QCOMPARE(count, 28);
}

void TestAsfAmc::sameCaptureAsBvh_data()
{
    QTest::addColumn<QString>("take");
    QTest::newRow("01_01") << u"01_01"_qs;
    QTest::newRow("01_03") << u"01_03"_qs;
}

void TestAsfAmc::sameCaptureAsBvh()
{
    QFETCH(QString, take);
    const QString amc = test::dataFile(u"cmu-asfamc/subjects/01/"_qs + take + u".amc"_qs);
    const QString bvh = test::dataFile(u"assimp-samples/"_qs + take + u".bvh"_qs);
    MS_REQUIRE_DATA(amc);
    MS_REQUIRE_DATA(bvh);
    const Result<Motion> fromAsf = MotionFile::loadFirst(amc);
    const Result<Motion> fromBvh = BvhReader::readFile(bvh);
    QVERIFY2(fromAsf.ok(), qPrintable(fromAsf.error()));
    QVERIFY2(fromBvh.ok(), qPrintable(fromBvh.error()));
    const std::vector<StickPose> a = test::stickTrajectory(*fromAsf);
    const std::vector<StickPose> b = test::stickTrajectory(*fromBvh);
    // CMU's BVH conversion starts with one extra frame, the skeleton's T pose.
    QCOMPARE(b.size(), a.size() + 1);
    const size_t frames = a.size();

    // The conversion also left out the thorax bone: its Neck and shoulders sit where the ASF
    // thorax starts, so the whole upper body is shifted by the thorax vector (7.45% of body
    // height). The expected BVH position of an upper-body joint is the ASF one minus that
    // vector; the lower body is compared as it is.
    const Skeleton &asf = fromAsf->skeleton();
    const int thorax = asf.indexOf(u"thorax"_qs), lowerneck = asf.indexOf(u"lowerneck"_qs);
    QVERIFY(thorax >= 0 && lowerneck >= 0);
    using S = StickJoint;
    const S upperBody[] = {S::Head,      S::Neck,       S::LeftShoulder, S::RightShoulder,
                           S::LeftElbow, S::RightElbow, S::LeftWrist,    S::RightWrist};
    std::vector<StickPose> expected = a;
    for (size_t f = 0; f < frames; ++f) {
        const std::vector<Eigen::Vector3d> p = worldPositions(*fromAsf, int(f));
        const Eigen::Vector3d shift = p[lowerneck] - p[thorax];
        for (S joint : upperBody)
            expected[f][toIndex(joint)] -= shift;
    }

    // Unit scale from the legs (the same numbers in both files, so about 1), then the rigid
    // alignment that best fits all frames.
    auto legs = [](const StickPose &p) {
        return (p[toIndex(S::LeftHip)] - p[toIndex(S::LeftKnee)]).norm() +
               (p[toIndex(S::LeftKnee)] - p[toIndex(S::LeftAnkle)]).norm();
    };
    const double scale = legs(b[1]) / legs(a[0]);
    QVERIFY2(std::abs(scale - 1) < 0.01, qPrintable(QString::number(scale)));
    Eigen::Matrix3Xd pa(3, frames * kStickJointCount), pb(3, frames * kStickJointCount);
    for (size_t f = 0; f < frames; ++f)
        for (int j = 0; j < kStickJointCount; ++j) {
            pa.col(f * kStickJointCount + j) = scale * expected[f][j];
            pb.col(f * kStickJointCount + j) = b[f + 1][j];
        }
    const Eigen::Matrix4d align = Eigen::umeyama(pa, pb, false);
    const double height = bodyHeight(b[1]);
    double worst = 0, sum = 0, worstRaw = 0;
    for (Eigen::Index i = 0; i < pa.cols(); ++i) {
        const Eigen::Vector3d p = (align * pa.col(i).homogeneous()).head<3>();
        const double e = (p - pb.col(i)).norm() / height;
        worst = std::max(worst, e);
        sum += e;
        const size_t f = size_t(i) / kStickJointCount;
        const int j = int(i % kStickJointCount);
        worstRaw = std::max(worstRaw, (scale * a[f][j] - b[f + 1][j]).norm() / height);
    }
    qInfo(
        "%s: %zu frames, unit scale %.5f, stick joint error mean %.4f%% max %.4f%% of body height "
        "(%.2f%% before the thorax correction)",
        qPrintable(take), frames, scale, 100 * sum / pa.cols(), 100 * worst, 100 * worstRaw);
    QVERIFY2(worst <= 0.02,
             qPrintable(QStringLiteral("max error %1% of body height").arg(100 * worst)));
}

void TestAsfAmc::findsTheSkeletonFile()
{
    QTemporaryDir dir;
    auto touch = [&](const QString &name) {
        QFile f(dir.filePath(name));
        QVERIFY(f.open(QIODevice::WriteOnly));
    };
    touch(u"07.asf"_qs);
    touch(u"07_02.amc"_qs);
    QCOMPARE(findAsfForAmc(dir.filePath(u"07_02.amc"_qs)), dir.filePath(u"07.asf"_qs));
    touch(u"07_02.asf"_qs);
    QCOMPARE(findAsfForAmc(dir.filePath(u"07_02.amc"_qs)), dir.filePath(u"07_02.asf"_qs));
    QTemporaryDir empty;
    QVERIFY(findAsfForAmc(empty.filePath(u"x.amc"_qs)).isEmpty());
}

void TestAsfAmc::hostileFiles_data()
{
    QTest::addColumn<QByteArray>("asf");
    QTest::addColumn<QByteArray>("amc");
    const QByteArray goodAsf =
        ":version 1.10\n:name t\n:units\n  length 1\n  angle deg\n:root\n  order TX TY TZ RX RY "
        "RZ\n"
        "  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n:bonedata\n  begin\n    id 1\n    name "
        "a\n"
        "    direction 0 1 0\n    length 2\n    axis 0 0 0 XYZ\n    dof rx ry rz\n  end\n"
        ":hierarchy\n  begin\n    root a\n  end\n";
    const QByteArray goodAmc =
        ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\na 1 2 3\n2\nroot 0 1 0 0 0 0\na 1 2 3\n";
    QTest::newRow("empty asf") << QByteArray() << goodAmc;
    QTest::newRow("empty amc") << goodAsf << QByteArray();
    QTest::newRow("garbage asf") << QByteArray("\xff\xfe\x00garbage", 10) << goodAmc;
    QTest::newRow("truncated asf") << goodAsf.left(goodAsf.size() / 2) << goodAmc;
    QByteArray nan = goodAmc;
    nan.replace("a 1 2 3\n2", "a nan 2 3\n2");
    QTest::newRow("NaN") << goodAsf << nan;
    QByteArray unknown = goodAsf;
    unknown.replace("root a", "root zz");
    QTest::newRow("unknown bone in hierarchy") << unknown << goodAmc;
    QByteArray cyclic = goodAsf;
    cyclic.replace("root a\n", "root a\n    a a\n");
    QTest::newRow("cycle") << cyclic << goodAmc;
    QByteArray fewValues = goodAmc;
    fewValues.replace("a 1 2 3\n2", "a 1\n2");
    QTest::newRow("missing values") << goodAsf << fewValues;
}

void TestAsfAmc::hostileFiles()
{
    QFETCH(QByteArray, asf);
    QFETCH(QByteArray, amc);
    QTemporaryDir dir;
    auto write = [&](const QString &name, const QByteArray &data) {
        QFile f(dir.filePath(name));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(data);
    };
    write(u"t.asf"_qs, asf);
    write(u"t.amc"_qs, amc);
    const Result<Motion> m = readAsfAmc(dir.filePath(u"t.asf"_qs), dir.filePath(u"t.amc"_qs));
    QVERIFY(!m.ok());
    QVERIFY(!m.error().isEmpty());
    QVERIFY2(!m.error().contains(u'\n'), qPrintable(m.error()));
    qInfo("%s", qPrintable(m.error()));
}

QTEST_GUILESS_MAIN(TestAsfAmc)
#include "test_asfamc.moc"
