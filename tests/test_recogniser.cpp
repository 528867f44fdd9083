#include <QTest>

class Placeholder : public QObject
{
    Q_OBJECT
private slots:
    void notYet() { QSKIP("being written"); }
};

QTEST_GUILESS_MAIN(Placeholder)
#include "test_recogniser.moc"
