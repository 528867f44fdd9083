// LatestOnly: of runs started one after the other only the newest result is handed on, on the
// context's thread; cancel() and a destroyed context hand on nothing; superseded work is told
// to stop.
#include "LatestOnly.h"

#include <QTest>
#include <QThread>

#include <atomic>
#include <chrono>
#include <thread>

using namespace ms;

class TestLatestOnly : public QObject
{
    Q_OBJECT

private slots:
    void onlyTheNewestIsDelivered();
    void cancelDeliversNothing();
    void supersededWorkIsToldToStop();
    void aDestroyedContextGetsNothing();
};

namespace {

// Work that takes a while, so that the runs overlap; returns n.
auto slowly(int n)
{
    return [n](const std::atomic<bool> &) {
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        return n;
    };
}

} // namespace

void TestLatestOnly::onlyTheNewestIsDelivered()
{
    QObject context;
    LatestOnly<int> latest(&context);
    QList<int> delivered;
    QThread *deliveredOn = nullptr;
    for (int n = 1; n <= 5; ++n)
        latest.run(slowly(n), [&](int value) {
            delivered << value;
            deliveredOn = QThread::currentThread();
        });
    QTRY_VERIFY(!latest.isRunning());
    QTest::qWait(50); // nothing late
    QCOMPARE(delivered, QList<int>{5});
    QCOMPARE(deliveredOn, context.thread());
}

void TestLatestOnly::cancelDeliversNothing()
{
    QObject context;
    LatestOnly<int> latest(&context);
    int delivered = 0;
    latest.run(slowly(1), [&](int) { ++delivered; });
    latest.cancel();
    QTRY_VERIFY(!latest.isRunning());
    QTest::qWait(50);
    QCOMPARE(delivered, 0);
}

void TestLatestOnly::supersededWorkIsToldToStop()
{
    QObject context;
    LatestOnly<int> latest(&context);
    std::atomic<bool> started = false, sawStop = false;
    latest.run(
        [&](const std::atomic<bool> &stop) {
            started = true;
            for (int i = 0; i < 500 && !stop; ++i)
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            sawStop = stop.load();
            return 1;
        },
        [](int) {});
    QTRY_VERIFY(started.load());
    int newest = 0;
    latest.run(slowly(7), [&](int) { newest = 7; });
    QTRY_VERIFY(sawStop.load());
    QTRY_COMPARE(newest, 7);
}

void TestLatestOnly::aDestroyedContextGetsNothing()
{
    int delivered = 0;
    auto context = std::make_unique<QObject>();
    LatestOnly<int> latest(context.get());
    std::atomic<bool> release = false;
    latest.run(
        [&](const std::atomic<bool> &) {
            while (!release)
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            return 1;
        },
        [&](int) { ++delivered; });
    context.reset(); // while the work runs, not cancelled
    release = true;
    QTRY_VERIFY(!latest.isRunning());
    QTest::qWait(50);
    QCOMPARE(delivered, 0);
}

QTEST_GUILESS_MAIN(TestLatestOnly)
#include "test_latestonly.moc"
