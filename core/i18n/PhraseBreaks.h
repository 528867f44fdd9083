#pragma once

#include <QString>

namespace ms {

// Where a line of Japanese may wrap. Text layout (Unicode's line breaking, as Qt does it) may
// break between any two kana or kanji, so a wrapped label can end a line inside a word
// ("できま" / "す。"), which a native reader stops at. Japanese is wrapped between phrases
// (bunsetsu): a word with the kana that inflect it and the particles after it. Without a
// dictionary a phrase is taken to end where kana are followed by a kanji or katakana word,
// unless the kana are one letter that is not a particle (the okurigana inside a compound such
// as 読み込み or 取り消し). Every other place between two Japanese letters gets a word joiner
// (U+2060: no width, no break), up to kLongestPhrase letters, so that a long phrase still fits
// a narrow label.
class PhraseBreaks
{
public:
    static constexpr QChar kWordJoiner = QChar(0x2060);
    static constexpr int kLongestPhrase = 12;

    // The text with word joiners between the letters of each Japanese phrase; any other text
    // is left as it is.
    static QString keptWhole(const QString &text);
    // The text without them: what it says, for comparing and copying.
    static QString plain(QString text);
    // Text for a label or a message that wraps, in the language now shown (QLocale's
    // default, which Translations::apply sets): kept whole where it is Japanese. Only for
    // showing: the joiners are not to reach a file, a name or the command line.
    static QString wrapped(const QString &text);
};

} // namespace ms
