#pragma once

#include <QRegularExpression>
#include <QString>

namespace ms {

// Where a clip's label (its content: "walk", "punch") comes from: a regular expression on the
// file's base name, whose group "label" (or first group) is the label, or else a sidecar JSON
// beside the file ("clip.json" with a string "label"). Bandai Namco's names take
// `^dataset-\d+_(?<label>[^_]+)_`.
class LabelRule
{
public:
    LabelRule() = default;
    // Empty pattern: sidecar only. Returns false (and keeps no pattern) for an invalid one.
    bool setPattern(const QString &pattern, QString *error = nullptr);
    QString pattern() const { return m_pattern.pattern(); }

    QString labelFor(const QString &path) const;

private:
    QRegularExpression m_pattern;
};

} // namespace ms
