#include "i18n/PhraseBreaks.h"

#include <QLocale>

namespace ms {

namespace {

enum class Letter { Other, Hiragana, Katakana, Kanji };

Letter letterOf(QChar c)
{
    const char16_t u = c.unicode();
    if (u >= 0x3041 && u <= 0x309F)
        return Letter::Hiragana;
    if ((u >= 0x30A1 && u <= 0x30FF && u != 0x30FB) || (u >= 0x31F0 && u <= 0x31FF) ||
        (u >= 0xFF66 && u <= 0xFF9F))
        return Letter::Katakana; // (not the middle dot, which may end a line)
    if ((u >= 0x4E00 && u <= 0x9FFF) || (u >= 0x3400 && u <= 0x4DBF) ||
        (u >= 0xF900 && u <= 0xFAFF) || (u >= 0x3005 && u <= 0x3007))
        return Letter::Kanji;
    return Letter::Other;
}

// The particles that end a phrase on their own, after a word: を, は, が and the like.
bool isParticle(QChar c)
{
    return QStringView(u"をはがにでとのもへやか").contains(c);
}

} // namespace

QString PhraseBreaks::keptWhole(const QString &text)
{
    QString out;
    out.reserve(text.size() + text.size() / 2);
    int phrase = 0; // letters since the last place a line may break
    int kana = 0;   // hiragana just before
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        out += c;
        const Letter here = letterOf(c);
        kana = here == Letter::Hiragana ? kana + 1 : 0;
        phrase = here == Letter::Other ? 0 : phrase + 1;
        if (i + 1 == text.size() || here == Letter::Other)
            continue;
        const Letter next = letterOf(text[i + 1]);
        if (next == Letter::Other)
            continue;
        const bool wordFollows =
            here == Letter::Hiragana && next != Letter::Hiragana && (kana > 1 || isParticle(c));
        if (wordFollows || phrase >= kLongestPhrase) {
            phrase = 0;
            continue;
        }
        out += kWordJoiner;
    }
    return out;
}

QString PhraseBreaks::wrapped(const QString &text)
{
    return QLocale().language() == QLocale::Japanese ? keptWhole(text) : text;
}

QString PhraseBreaks::plain(QString text)
{
    return text.remove(kWordJoiner);
}

} // namespace ms
