// The Floor Plan panel's own handling (issue 25): a pin dragged slides along the route as one
// undo step, the wheel zooms about the cursor, the middle button pans, and Home frames the
// route again; a view the user chose is not reframed by the next edit.

#include "FloorPlanView.h"
#include "compose/RouteBend.h"
#include "project/Storyboard.h"

#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>

using namespace ms;

namespace {

void moveTo(QWidget *widget, const QPointF &at, Qt::MouseButtons held)
{
    QMouseEvent move(QEvent::MouseMove, at, widget->mapToGlobal(at), Qt::NoButton, held, {});
    QCoreApplication::sendEvent(widget, &move);
}

void wheel(QWidget *widget, const QPointF &at, int degrees8ths)
{
    QWheelEvent event(at, widget->mapToGlobal(at), {}, {0, degrees8ths}, Qt::NoButton, {},
                      Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(widget, &event);
}

} // namespace

class TestFloorPlan : public QObject
{
    Q_OBJECT
private slots:
    void init()
    {
        m_board = std::make_unique<Storyboard>();
        Sketch sketch;
        sketch.keyframes = {SketchKeyframe{}, SketchKeyframe{}};
        sketch.keyframes[1].time = 1;
        sketch.path.points = {{0, 0}, {10, 0}};
        sketch.path.pins = {{1, 0.5}};
        m_board->reset(sketch);
        m_stack = std::make_unique<QUndoStack>();
        m_plan = std::make_unique<FloorPlanView>();
        m_plan->setStoryboard(m_board.get());
        m_plan->setUndoStack(m_stack.get());
        m_plan->setCurrentKeyframe(1);
        m_plan->resize(400, 300);
        m_plan->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_plan.get()));
    }
    void cleanup()
    {
        m_plan.reset();
        m_stack.reset();
        m_board.reset();
    }

    void aDraggedPinSlidesAlongTheRoute()
    {
        FloorPlanView *plan = m_plan.get();
        const QPointF pin = plan->toScreen({5, 0});
        QTest::mousePress(plan, Qt::LeftButton, {}, pin.toPoint());
        // Off the route to one side: the pin stays on it, at the nearest point.
        for (int i = 1; i <= 10; ++i)
            moveTo(plan, plan->toScreen({5 + 0.25 * i, 0.4}), Qt::LeftButton);
        QTest::mouseRelease(plan, Qt::LeftButton, {}, plan->toScreen({7.5, 0.4}).toPoint());
        QCOMPARE(m_board->sketch().path.pins.size(), size_t(1));
        QCOMPARE(m_board->sketch().path.pins[0].keyframe, 1);
        QVERIFY2(std::abs(m_board->sketch().path.pins[0].at - 0.75) < 0.01,
                 qPrintable(QString::number(m_board->sketch().path.pins[0].at)));
        // The route itself is as it was: a drag from a pin draws none.
        QCOMPARE(m_board->sketch().path.points.size(), size_t(2));
        QCOMPARE(m_stack->count(), 1);
        m_stack->undo();
        QCOMPARE(m_board->sketch().path.pins[0].at, 0.5);
        // A click on the current keyframe's pin still takes it off.
        QTest::mouseClick(plan, Qt::LeftButton, {}, plan->toScreen({5, 0}).toPoint());
        QVERIFY(m_board->sketch().path.pins.empty());
    }

    void theWheelZoomsAboutTheCursorAndTheMiddleButtonPans()
    {
        FloorPlanView *plan = m_plan.get();
        const QPointF cursor(300, 100);
        const Eigen::Vector2d under = plan->toFloor(cursor);
        const double before = (plan->toScreen({1, 0}) - plan->toScreen({0, 0})).x();
        wheel(plan, cursor, 240); // two notches in
        const double after = (plan->toScreen({1, 0}) - plan->toScreen({0, 0})).x();
        QVERIFY2(after > 1.4 * before, qPrintable(u"%1 -> %2"_qs.arg(before).arg(after)));
        QVERIFY((plan->toFloor(cursor) - under).norm() < 1e-9);

        // Panned by 50 pixels to the left: the floor under the cursor moves with it.
        QTest::mousePress(plan, Qt::MiddleButton, {}, QPoint(200, 150));
        moveTo(plan, QPointF(150, 150), Qt::MiddleButton);
        QTest::mouseRelease(plan, Qt::MiddleButton, {}, QPoint(150, 150));
        const Eigen::Vector2d moved = plan->toFloor(QPointF(250, 100));
        QVERIFY2((moved - under).norm() < 1e-9, "the floor point followed the drag");
        QCOMPARE(m_stack->count(), 0); // the view is no edit

        // The user's view stays through an edit of the route...
        const QPointF origin = plan->toScreen({0, 0});
        m_board->setRoute({{0, 0}, {30, 0}});
        QCOMPARE(plan->toScreen({0, 0}), origin);
        // ... until Home frames the route again: all 30 m of it in the widget.
        QTest::keyClick(plan, Qt::Key_Home);
        QVERIFY(plan->toScreen({0, 0}).x() >= 0 && plan->toScreen({30, 0}).x() <= plan->width());
    }

private:
    std::unique_ptr<Storyboard> m_board;
    std::unique_ptr<QUndoStack> m_stack;
    std::unique_ptr<FloorPlanView> m_plan;
};

QTEST_MAIN(TestFloorPlan)
#include "test_floorplan.moc"
