// Japanese wrapped between phrases, not inside words (issue 24): where PhraseBreaks lets a line
// of Japanese break, how a wrapped label then lays it out, and that only what is shown gets it.

#include "i18n/PhraseBreaks.h"
#include "i18n/Translations.h"

#include <QCoreApplication>
#include <QFont>
#include <QFontMetricsF>
#include <QTest>
#include <QTextLayout>

using namespace ms;

namespace {

// The text as phrases, '|' where a line may break between two Japanese letters.
QString phrasesOf(const QString &kept)
{
    QString out;
    for (qsizetype i = 0; i < kept.size(); ++i) {
        if (kept[i] == PhraseBreaks::kWordJoiner)
            continue;
        out += kept[i];
        const bool japanese = kept[i].unicode() >= 0x3000;
        if (i + 1 < kept.size() && japanese && kept[i + 1].unicode() >= 0x3000 &&
            kept[i + 1] != PhraseBreaks::kWordJoiner && kept[i + 1] != u'。' &&
            kept[i + 1] != u'、' && kept[i] != u'。' && kept[i] != u'、')
            out += u'|';
    }
    return out;
}

// The lines a word-wrapped label of `width` pixels shows the text in.
QStringList wrapped(const QString &text, double width)
{
    QTextLayout layout(text, QFont());
    QTextOption option;
    option.setWrapMode(QTextOption::WordWrap);
    layout.setTextOption(option);
    QStringList lines;
    layout.beginLayout();
    for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
        line.setLineWidth(width);
        lines << PhraseBreaks::plain(text.mid(line.textStart(), line.textLength()));
    }
    layout.endLayout();
    return lines;
}

} // namespace

class TestPhraseBreaks : public QObject
{
    Q_OBJECT

private slots:
    void phrasesEndAfterTheirKana_data();
    void phrasesEndAfterTheirKana();
    void longPhrasesStillBreak();
    void labelsWrapBetweenPhrases();
    void onlyWhatIsShownIsKeptWhole();
};

void TestPhraseBreaks::phrasesEndAfterTheirKana_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("phrases");
    QTest::newRow("particles") << u"ノードを選ぶとパラメーターを編集できます。"_qs
                               << u"ノードを|選ぶと|パラメーターを|編集できます。"_qs;
    QTest::newRow("okurigana in compounds")
        << u"読み込みの取り消し"_qs << u"読み込みの|取り消し"_qs;
    QTest::newRow("inflected") << u"スケッチが小さすぎて認識できません"_qs
                               << u"スケッチが|小さすぎて|認識できません"_qs;
    QTest::newRow("placeholders and spaces")
        << u"%1 には入力 %2 がありません"_qs << u"%1 には|入力 %2 がありません"_qs;
    QTest::newRow("after a sentence")
        << u"保存しました。次に書き出します。"_qs << u"保存しました。次に|書き出します。"_qs;
    QTest::newRow("English") << u"Select a node to edit its parameters."_qs
                             << u"Select a node to edit its parameters."_qs;
}

void TestPhraseBreaks::phrasesEndAfterTheirKana()
{
    QFETCH(QString, text);
    QFETCH(QString, phrases);
    const QString kept = PhraseBreaks::keptWhole(text);
    QCOMPARE(phrasesOf(kept), phrases);
    QCOMPARE(PhraseBreaks::plain(kept), text);
}

void TestPhraseBreaks::longPhrasesStillBreak()
{
    // Twenty kanji with no kana: a narrow label must still find somewhere to wrap.
    const QString run = u"動作捕捉資料庫検索結果一覧表示設定項目変更履歴"_qs;
    const QString kept = PhraseBreaks::keptWhole(run);
    QCOMPARE(phrasesOf(kept).count(u'|'), int(run.size() - 1) / PhraseBreaks::kLongestPhrase);
}

void TestPhraseBreaks::labelsWrapBetweenPhrases()
{
    // The inspector's placeholder, which wrapped as 「…編集できま」「す。」.
    const QString text = u"ノードを選ぶとパラメーターを編集できます。"_qs;
    const QStringList phrases = {u"ノードを"_qs, u"選ぶと"_qs, u"パラメーターを"_qs,
                                 u"編集できます。"_qs};
    auto wholePhrases = [&](QString line) {
        for (const QString &phrase : phrases)
            if (line.startsWith(phrase))
                line.remove(0, phrase.size());
        return line.isEmpty();
    };
    const QString kept = PhraseBreaks::keptWhole(text);
    const QFontMetricsF metrics{QFont()};
    const double longest = metrics.horizontalAdvance(u"パラメーターを"_qs) + 1;
    bool brokeInsideAWord = false;
    for (double width = longest; width < metrics.horizontalAdvance(text); width += 7) {
        const QStringList lines = wrapped(kept, width);
        QCOMPARE(lines.join(QString()), text);
        for (const QString &line : lines)
            QVERIFY2(wholePhrases(line), qPrintable(lines.join(u" / "_qs)));
        // Without the joiners, the layout breaks inside words at some width.
        for (const QString &line : wrapped(text, width))
            brokeInsideAWord = brokeInsideAWord || !wholePhrases(line);
    }
    QVERIFY(brokeInsideAWord);
}

void TestPhraseBreaks::onlyWhatIsShownIsKeptWhole()
{
    const char *source = "Select a node to edit its parameters.";
    Translations::apply(u"ja"_qs);
    // What the program says stays plain (a file, a name, the command line get no joiners)...
    const QString plain = QCoreApplication::translate("ms::NodeInspector", source);
    QCOMPARE(plain, u"ノードを選ぶとパラメーターを編集できます。"_qs);
    // ...and what a wrapped label shows keeps its phrases whole, in Japanese only.
    QCOMPARE(PhraseBreaks::wrapped(plain), PhraseBreaks::keptWhole(plain));
    QVERIFY(PhraseBreaks::wrapped(plain).contains(PhraseBreaks::kWordJoiner));
    Translations::apply(u"en"_qs);
    QCOMPARE(PhraseBreaks::wrapped(plain), plain);
    QCOMPARE(QCoreApplication::translate("ms::NodeInspector", source), QString::fromLatin1(source));
}

QTEST_MAIN(TestPhraseBreaks)
#include "test_phrasebreaks.moc"
