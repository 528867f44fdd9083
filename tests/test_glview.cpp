// The OpenGL 3D viewport on a real X display (Xvfb with Mesa's llvmpipe in CI): what it
// draws, how it frames a clip, how the camera answers the mouse, the feet on the ground, the
// side-by-side view of a sketch and its matched pose, and the QPainter fallback where GL is
// not to be had. CTest runs it twice: on xcb (the GL tests) and on the offscreen platform
// (the fallback).
#include "GlSkeletonView.h"
#include "GlSkeletonViewport.h"
#include "GlTestMain.h"
#include "SkeletonView.h"
#include "SkeletonViewFactory.h"
#include "SketchPoseView.h"
#include "TestData.h"
#include "analysis/BodyFrame.h"
#include "demo/DemoPerformances.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "sketch/SketchSynthesizer.h"

#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <QWheelEvent>

#include <cmath>
#include <numbers>

using namespace ms;

namespace {

const QString kBandaiPunch = u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/"
                             u"dataset-1_punch_normal_001.bvh"_qs;

std::shared_ptr<const Motion> demo(const QString &action)
{
    auto motion = std::make_shared<Motion>(DemoPerformances::perform(action, u"normal"_qs));
    motion->setName(action);
    return motion;
}

// The same motion turned by `degrees` about world up, as if performed facing elsewhere.
std::shared_ptr<const Motion> turned(std::shared_ptr<const Motion> motion, double degrees)
{
    auto copy = std::make_shared<Motion>(*motion);
    const Eigen::Quaterniond turn(
        Eigen::AngleAxisd(degrees * std::numbers::pi / 180, Eigen::Vector3d::UnitY()));
    for (int f = 0; f < copy->frameCount(); ++f) {
        copy->rotation(f, 0) = turn * copy->rotation(f, 0);
        copy->rootTranslation(f) = turn * copy->rootTranslation(f);
    }
    return copy;
}

// GL widgets render once they are on screen.
bool showOnScreen(QWidget &view, QSize size = {640, 480})
{
    view.resize(size);
    view.show();
    return QTest::qWaitForWindowExposed(&view);
}

bool isRed(QRgb p)
{
    return qRed(p) > 150 && qRed(p) > qGreen(p) + 50 && qRed(p) > qBlue(p) + 50;
}

bool isBlue(QRgb p)
{
    return qBlue(p) > 150 && qBlue(p) > qRed(p) + 60;
}

int differing(const QImage &a, const QImage &b)
{
    int n = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); ++y)
        for (int x = 0; x < std::min(a.width(), b.width()); ++x)
            n += qAbs(qGray(a.pixel(x, y)) - qGray(b.pixel(x, y))) > 6;
    return n;
}

void drag(QWidget *widget, QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {})
{
    QMouseEvent press(QEvent::MouseButtonPress, from, widget->mapToGlobal(from), Qt::LeftButton,
                      Qt::LeftButton, modifiers);
    QApplication::sendEvent(widget, &press);
    for (int i = 1; i <= 5; ++i) {
        const QPoint at = from + (to - from) * i / 5;
        QMouseEvent move(QEvent::MouseMove, at, widget->mapToGlobal(at), Qt::NoButton,
                         Qt::LeftButton, modifiers);
        QApplication::sendEvent(widget, &move);
    }
    QMouseEvent release(QEvent::MouseButtonRelease, to, widget->mapToGlobal(to), Qt::LeftButton,
                        Qt::NoButton, modifiers);
    QApplication::sendEvent(widget, &release);
}

// The projected box of every joint at the shown frame.
QRectF projectedBounds(const GlSkeletonView &view)
{
    QRectF box;
    for (const Eigen::Vector3d &p : view.pose().positions) {
        const QPointF q = view.project(p);
        box = box.isNull() ? QRectF(q, QSizeF(1e-6, 1e-6))
                           : box.united(QRectF(q, QSizeF(1e-6, 1e-6)));
    }
    return box;
}

} // namespace

class TestGlView : public QObject
{
    Q_OBJECT
private slots:
    void factoryChoosesByPlatform();
    void drawsLimbsInSideColorsAndTheGrid_data();
    void drawsLimbsInSideColorsAndTheGrid();
    void framesTheWholeClip();
    void bothViewsStartFromTheBodysFront();
    void orbitPanAndZoom();
    void scrubbingChangesThePicture();
    void feetOnTheGround();
    void sideBySideSeesThePoseAsTheSketchWasRead();

private:
    bool needGl();
};

bool TestGlView::needGl()
{
    QString why;
    if (!glViewportAvailable(&why)) {
        qWarning("no OpenGL viewport here: %s", qPrintable(why));
        return false;
    }
    return true;
}

#define MS_REQUIRE_GL()                                                                            \
    do {                                                                                           \
        if (!needGl())                                                                             \
            QSKIP("needs an X display with OpenGL 3.3 (scripts/test.sh starts Xvfb)");             \
    } while (false)

void TestGlView::factoryChoosesByPlatform()
{
    QWidget parent;
    QString why;
    SkeletonViewport *view = createSkeletonView(&parent, &why);
    QVERIFY(view);
    QVERIFY(!why.isEmpty());
    if (QGuiApplication::platformName() == u"offscreen") {
        // The tests' platform: no GL to show, so the QPainter view, and the log says why.
        QVERIFY2(qobject_cast<SkeletonView *>(view), qPrintable(why));
        QVERIFY2(why.contains(u"offscreen"), qPrintable(why));
        QVERIFY(!view->supportsComparison());
        return;
    }
    MS_REQUIRE_GL();
    QVERIFY2(qobject_cast<GlSkeletonViewport *>(view), qPrintable(why));
    QVERIFY(view->supportsComparison());
    qInfo("%s", qPrintable(why));
}

void TestGlView::drawsLimbsInSideColorsAndTheGrid_data()
{
    QTest::addColumn<QString>("source");
    QTest::newRow("demo punch") << u"demo"_qs;
    QTest::newRow("Bandai punch") << kBandaiPunch;
}

void TestGlView::drawsLimbsInSideColorsAndTheGrid()
{
    MS_REQUIRE_GL();
    QFETCH(QString, source);
    std::shared_ptr<const Motion> motion;
    if (source == u"demo") {
        motion = demo(u"punch"_qs);
    } else {
        const QString path = test::dataFile(source);
        MS_REQUIRE_DATA(path);
        Result<std::vector<Motion>> loaded = MotionFile::load(path);
        QVERIFY2(loaded, qPrintable(loaded.error()));
        motion = std::make_shared<Motion>(std::move(loaded->front()));
    }
    GlSkeletonView view;
    QVERIFY(showOnScreen(view));
    view.setMotion(motion);
    const QImage image = view.grabFramebuffer();
    QVERIFY2(!view.renderer().isEmpty(), "the GL context never initialised");
    int red = 0, blue = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            red += isRed(image.pixel(x, y));
            blue += isBlue(image.pixel(x, y));
        }
    QVERIFY2(red > 300 && blue > 300, qPrintable(u"red %1, blue %2 pixels"_qs.arg(red).arg(blue)));

    // The grid: switching it off changes the floor around the figure, not just a few pixels.
    view.setGridVisible(false);
    const QImage bare = view.grabFramebuffer();
    const int gridPixels = differing(image, bare);
    QVERIFY2(gridPixels > 2000, qPrintable(QString::number(gridPixels)));
    image.save(QDir::temp().filePath(
        u"test_glview_%1.png"_qs.arg(source == u"demo" ? u"demo"_qs : u"bandai"_qs)));
}

void TestGlView::framesTheWholeClip()
{
    MS_REQUIRE_GL();
    for (const QString &action : {u"punch"_qs, u"walk"_qs, u"jump"_qs}) {
        GlSkeletonView view;
        QVERIFY(showOnScreen(view));
        view.setMotion(demo(action));
        const QRectF center(0.05 * view.width(), 0.05 * view.height(), 0.9 * view.width(),
                            0.9 * view.height());
        // Every frame of the clip stays inside the central 90% of the view.
        for (int f = 0; f < view.motion()->frameCount(); f += 3) {
            view.setFrame(f);
            const QRectF box = projectedBounds(view);
            QVERIFY2(center.contains(box), qPrintable(u"%1 frame %2 at %3,%4 %5x%6"_qs.arg(action)
                                                          .arg(f)
                                                          .arg(box.x())
                                                          .arg(box.y())
                                                          .arg(box.width())
                                                          .arg(box.height())));
        }
        // The figure fills the view instead of sitting small in its middle, a walk too: the
        // camera frames the body and follows it, not the metres it covers.
        view.setFrame(0);
        const QRectF box = projectedBounds(view);
        QVERIFY2(box.height() > 0.45 * view.height(),
                 qPrintable(u"%1: %2 of %3"_qs.arg(action).arg(box.height()).arg(view.height())));
        if (action == u"walk") {
            // Follow Root off: the whole path in view, the figure smaller.
            view.setFollowRoot(false);
            view.setFrame(0);
            QVERIFY(projectedBounds(view).height() < 0.8 * box.height());
            view.setFollowRoot(true);
            view.setFrame(0);
        }
        // What is drawn is where project() says: the coloured limbs lie within the joints'
        // box widened by a limb's thickness.
        const QImage image = view.grabFramebuffer();
        const double margin = 0.08 * box.height() + 4;
        const QRectF allowed = box.adjusted(-margin, -margin, margin, margin);
        const QRect gizmo(0, image.height() - 70, 70, 70); // the axes in the corner
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                if ((isRed(image.pixel(x, y)) || isBlue(image.pixel(x, y))) &&
                    !gizmo.contains(x, y))
                    QVERIFY2(
                        allowed.contains(QPointF(x, y)),
                        qPrintable(u"%1: limb pixel at %2,%3 outside %4,%5 %6x%7"_qs.arg(action)
                                       .arg(x)
                                       .arg(y)
                                       .arg(allowed.x())
                                       .arg(allowed.y())
                                       .arg(allowed.width())
                                       .arg(allowed.height())));
    }
}

void TestGlView::bothViewsStartFromTheBodysFront()
{
    // However a clip faces, a view given it looks at the body's front from 35° to its side
    // (its left as seen), a little from above: the QPainter fallback as the OpenGL view.
    const bool gl = glViewportAvailable();
    for (const double facing : {0.0, 120.0, -100.0}) {
        const std::shared_ptr<const Motion> motion = turned(demo(u"walk"_qs), facing);
        const Result<HumanoidMap> map = HumanoidMap::detect(*motion);
        QVERIFY(map);
        const Eigen::Vector3d forward = bodyForward(map->stickPose(worldPositions(*motion, 0)));
        const double heading = std::atan2(forward.x(), forward.z()) * 180 / std::numbers::pi;
        SkeletonView painted;
        painted.resize(640, 480);
        std::unique_ptr<GlSkeletonViewport> drawn;
        std::vector<SkeletonViewport *> views{&painted};
        if (gl) {
            drawn = std::make_unique<GlSkeletonViewport>();
            drawn->resize(640, 480);
            views.push_back(drawn.get());
        }
        for (SkeletonViewport *view : views) {
            view->setCamera(OrbitCamera{}); // wherever the user had turned it
            view->setMotion(motion);
            const QString what =
                u"%1 facing %2°"_qs.arg(QLatin1String(view->metaObject()->className())).arg(facing);
            QVERIFY2(std::abs(std::remainder(view->yaw() - heading - 35, 360.0)) < 1e-6,
                     qPrintable(what + u": yaw %1, heading %2"_qs.arg(view->yaw()).arg(heading)));
            QVERIFY2(view->pitch() > 5 && view->pitch() < 20, qPrintable(what));
            // The eye is on the body's front side.
            const OrbitCamera camera = view->camera();
            const Eigen::Vector3d toEye = camera.eye() - camera.target;
            QVERIFY2(Eigen::Vector2d(toEye.x(), toEye.z())
                             .normalized()
                             .dot(Eigen::Vector2d(forward.x(), forward.z()).normalized()) > 0.8,
                     qPrintable(what));
        }
    }
}

void TestGlView::orbitPanAndZoom()
{
    MS_REQUIRE_GL();
    GlSkeletonView view;
    QVERIFY(showOnScreen(view));
    view.setMotion(demo(u"wave"_qs));
    const QImage before = view.grabFramebuffer();
    const double yaw = view.yaw(), pitch = view.pitch();
    // 50 pixels to the right turn the scene right: the camera's heading by -0.4° a pixel.
    drag(&view, {320, 240}, {370, 240});
    QCOMPARE(std::remainder(view.yaw() - (yaw - 50 * OrbitCamera::kDegreesPerPixel), 360.0) + 1,
             1.0);
    QCOMPARE(view.pitch(), pitch);
    const QImage orbited = view.grabFramebuffer();
    QVERIFY2(differing(before, orbited) > 2000,
             qPrintable(QString::number(differing(before, orbited))));
    // Down looks from higher up.
    drag(&view, {320, 240}, {320, 265});
    QCOMPARE(view.pitch(), pitch + 25 * OrbitCamera::kDegreesPerPixel);

    // Shift+drag pans: the target moves with the cursor, the direction stays.
    const Eigen::Vector3d target = view.camera().target;
    const QPointF seen = view.project(target);
    drag(&view, {320, 240}, {360, 220}, Qt::ShiftModifier);
    QCOMPARE(view.yaw() + 1, yaw - 50 * OrbitCamera::kDegreesPerPixel + 1);
    QVERIFY((view.camera().target - target).norm() > 1e-6);
    const QPointF moved = view.project(target);
    QVERIFY2(
        std::abs(moved.x() - seen.x() - 40) < 1 && std::abs(moved.y() - seen.y() + 20) < 1,
        qPrintable(u"%1,%2 -> %3,%4"_qs.arg(seen.x()).arg(seen.y()).arg(moved.x()).arg(moved.y())));

    // The wheel zooms in; Reset View comes back to the framed default.
    const double distance = view.camera().distance;
    QWheelEvent wheel(QPointF(320, 240), view.mapToGlobal(QPointF(320, 240)), {}, {0, 240},
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    const double zoomed = view.camera().distance;
    QVERIFY(zoomed < distance * 0.9);
    // F (the context menu's Frame All) frames the figure again from where the camera looks.
    QAction *frameAll = nullptr;
    for (QAction *action : view.actions())
        if (action->shortcut() == QKeySequence(Qt::Key_F))
            frameAll = action;
    QVERIFY(frameAll);
    QCOMPARE(frameAll->text(), u"&Frame All"_qs);
    frameAll->trigger();
    QVERIFY2(
        view.camera().distance > zoomed * 1.05 && view.camera().distance < distance * 1.5,
        qPrintable(
            u"%1 (zoomed %2, framed %3)"_qs.arg(view.camera().distance).arg(zoomed).arg(distance)));
    QCOMPARE(view.yaw(), yaw - 50 * OrbitCamera::kDegreesPerPixel);
    view.resetView();
    QCOMPARE(view.yaw() + 1, yaw + 1);
    QCOMPARE(view.pitch(), pitch);
    QVERIFY(differing(before, view.grabFramebuffer()) < 50);
}

void TestGlView::scrubbingChangesThePicture()
{
    MS_REQUIRE_GL();
    GlSkeletonView view;
    QVERIFY(showOnScreen(view));
    view.setMotion(demo(u"kick"_qs));
    const QImage first = view.grabFramebuffer();
    view.setFrame(view.motion()->frameCount() / 2);
    QCOMPARE(view.frame(), view.motion()->frameCount() / 2);
    const QImage middle = view.grabFramebuffer();
    QVERIFY2(differing(first, middle) > 500, qPrintable(QString::number(differing(first, middle))));
    view.setFrame(0);
    QCOMPARE(differing(first, view.grabFramebuffer()), 0);
}

void TestGlView::feetOnTheGround()
{
    MS_REQUIRE_GL();
    GlSkeletonView view;
    QVERIFY(showOnScreen(view));
    // A walk always has a foot down, and one foot at a time while the other swings.
    view.setMotion(demo(u"walk"_qs));
    const int frames = view.motion()->frameCount();
    int some = 0, single = 0;
    for (int f = 0; f < frames; ++f) {
        view.setFrame(f);
        const auto contacts = view.footContacts();
        some += contacts[0] || contacts[1];
        single += contacts[0] != contacts[1];
    }
    QVERIFY2(
        some > 0.9 * frames && single > 0.2 * frames,
        qPrintable(u"%1 frames with a foot down, %2 with one, of %3"_qs.arg(some).arg(single).arg(
            frames)));
    // The planted foot is highlighted on screen (the contact ring and the glowing joints).
    view.setFrame(0);
    const QImage image = view.grabFramebuffer();
    int amber = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            amber += qRed(p) > 150 && qGreen(p) > 110 && qBlue(p) < qGreen(p) - 40 &&
                     qRed(p) > qBlue(p) + 80;
        }
    QVERIFY2(amber > 40, qPrintable(QString::number(amber)));

    // In the air during a jump: no foot down at the top of it.
    view.setMotion(demo(u"jump"_qs));
    bool airborne = false;
    for (int f = 0; f < view.motion()->frameCount(); ++f) {
        view.setFrame(f);
        airborne = airborne || (!view.footContacts()[0] && !view.footContacts()[1]);
    }
    QVERIFY(airborne);
}

void TestGlView::sideBySideSeesThePoseAsTheSketchWasRead()
{
    MS_REQUIRE_GL();
    std::shared_ptr<const Motion> motion = demo(u"punch"_qs);
    const int frame = motion->frameCount() / 2;
    const Result<HumanoidMap> map = HumanoidMap::detect(*motion);
    QVERIFY(map);
    const StickPose world = map->stickPose(worldPositions(*motion, frame));
    const StickPose body = toBodyFrame(world, bodyHeight(world));
    SketchCamera camera;
    camera.yaw = 0.9;
    camera.pitch = 0.3;
    const SynthesisedKeyframe drawn = SketchSynthesizer(7).draw(body, camera);

    GlSkeletonViewport viewport;
    QVERIFY(showOnScreen(viewport, {900, 480}));
    viewport.setMotion(motion);
    const double yaw = viewport.yaw();
    SketchComparison comparison;
    comparison.strokes = drawn.strokes;
    comparison.yaw = camera.yaw;
    comparison.pitch = camera.pitch;
    comparison.frame = frame;
    comparison.caption = u"keyframe 1"_qs;
    viewport.setComparison(comparison);
    viewport.setSideBySide(true);
    QVERIFY(viewport.sideBySide());
    QVERIFY(viewport.sketchView()->isVisible());
    QVERIFY2(viewport.sketchView()->figure(), "the sketch panel recognises the strokes");
    QCOMPARE(viewport.frame(), frame);
    GlSkeletonView *view = viewport.glView();
    QVERIFY(view->width() < viewport.width() * 0.6);

    // The 3D view's picture of the pose is the drawing's, up to position and scale: project
    // the stick joints and compare them with where the synthesiser drew them.
    const auto shapeError = [&](const GlSkeletonView &v) {
        const StickJoint joints[] = {
            StickJoint::Neck,      StickJoint::LeftElbow,  StickJoint::RightElbow,
            StickJoint::LeftWrist, StickJoint::RightWrist, StickJoint::LeftKnee,
            StickJoint::RightKnee, StickJoint::LeftAnkle,  StickJoint::RightAnkle};
        const QPointF pelvis = v.project(world[size_t(toIndex(StickJoint::Pelvis))]);
        const Eigen::Vector2d drawnPelvis = drawn.joints[size_t(toIndex(StickJoint::Pelvis))];
        std::vector<Eigen::Vector2d> a, b;
        double sa = 0, sb = 0;
        for (StickJoint j : joints) {
            const QPointF p = v.project(world[size_t(toIndex(j))]) - pelvis;
            a.emplace_back(p.x(), p.y());
            b.push_back(drawn.joints[size_t(toIndex(j))] - drawnPelvis);
            sa += a.back().squaredNorm();
            sb += b.back().squaredNorm();
        }
        double error = 0;
        for (size_t i = 0; i < a.size(); ++i)
            error += (a[i] / std::sqrt(sa) - b[i] / std::sqrt(sb)).norm();
        return error / double(a.size());
    };
    viewport.grab().save(QDir::temp().filePath(u"test_glview_side_by_side.png"_qs));
    const double error = shapeError(*view);
    QVERIFY2(error < 0.02, qPrintable(QString::number(error)));
    QCOMPARE(
        std::remainder(view->yaw() - (view->headingAt(frame) + camera.yaw * 180 / std::numbers::pi),
                       360.0) +
            1,
        1.0);

    // A different view would not match: the comparison means something.
    OrbitCamera other = view->camera();
    other.yaw += 90;
    view->setCamera(other);
    QVERIFY2(shapeError(*view) > 5 * error + 0.03, qPrintable(QString::number(shapeError(*view))));

    // Leaving side-by-side gives the camera back.
    viewport.setSideBySide(false);
    QVERIFY(!viewport.sketchView()->isVisible());
    QCOMPARE(viewport.yaw() + 1, yaw + 1);
    // A new motion drops the comparison: it was matched in the old one.
    viewport.setMotion(demo(u"kick"_qs));
    QVERIFY(!viewport.comparison());
}

int main(int argc, char **argv)
{
    return test::runGlTests<TestGlView>(argc, argv);
}

#include "test_glview.moc"
