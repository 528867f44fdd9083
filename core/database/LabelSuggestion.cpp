#include "database/LabelSuggestion.h"

#include "database/MotionDatabase.h"

#include <QFileInfo>

#include <QRegularExpression>
#include <QSet>

#include <algorithm>
#include <vector>

namespace ms {

namespace {

constexpr double kPresent = 0.8; // of the names that must have the label word

// A word as a pattern: itself, its numbers as \d+.
QString spelled(const QString &word)
{
    static const QRegularExpression number(QStringLiteral("\\d+"));
    QString out;
    qsizetype from = 0;
    for (auto it = number.globalMatch(word); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        out += QRegularExpression::escape(word.mid(from, m.capturedStart() - from)) +
               QStringLiteral("\\d+");
        from = m.capturedEnd();
    }
    return out + QRegularExpression::escape(word.mid(from));
}

// The pattern with names split into words at `separator` alone, or nothing.
std::optional<QString> patternSplitAt(const QStringList &names, QChar separator)
{
    // A label is letters, joined inside by other punctuation (Bandai's walk-turn-left).
    const QString other = QStringLiteral("-_. ").remove(separator);
    const QRegularExpression label(
        QStringLiteral("^\\p{L}+([%1]\\p{L}+)*$").arg(QRegularExpression::escape(other)));
    std::vector<QStringList> words;
    qsizetype longest = 0;
    for (const QString &name : names) {
        words.push_back(name.split(separator));
        longest = std::max(longest, words.back().size());
    }
    const double count = double(names.size());
    const QString sep = QRegularExpression::escape(QString(separator));
    const QString anyWord = QStringLiteral("[^%1]+").arg(sep);
    QString prefix = QStringLiteral("^");
    for (qsizetype place = 0; place < longest; ++place) {
        QSet<QString> values, spellings;
        int present = 0, labels = 0;
        for (const QStringList &w : words) {
            if (place >= w.size())
                continue;
            ++present;
            values.insert(w[place]);
            spellings.insert(spelled(w[place]));
            labels += label.match(w[place]).hasMatch();
        }
        if (labels == present && present >= kPresent * count && values.size() >= 2 &&
            values.size() <= count / 2)
            return prefix + QStringLiteral("(?<label>%1)").arg(anyWord);
        // A place before the label is in every name, followed by a word, for the prefix to
        // match them all.
        for (const QStringList &w : words)
            if (place + 1 >= w.size())
                return std::nullopt;
        prefix += (spellings.size() == 1 ? *spellings.begin() : anyWord) + sep;
    }
    return std::nullopt;
}

} // namespace

std::optional<QString> LabelSuggestion::patternFor(const QStringList &names)
{
    if (names.size() < 4)
        return std::nullopt;
    for (const QChar separator : {u'_', u'-', u' ', u'.'})
        if (std::optional<QString> pattern = patternSplitAt(names, separator))
            return pattern;
    return std::nullopt;
}

std::optional<QString> LabelSuggestion::patternFor(const MotionDatabase &database)
{
    QStringList names;
    QString last;
    for (const DatabaseMotion &motion : database.motions()) {
        if (motion.path != last)
            names << QFileInfo(motion.path).completeBaseName();
        last = motion.path;
    }
    return patternFor(names);
}

std::optional<QString> LabelSuggestion::forUnlabelled(const MotionDatabase &database)
{
    for (const DatabaseMotion &motion : database.motions())
        if (!motion.label.isEmpty())
            return std::nullopt;
    return patternFor(database);
}

} // namespace ms
