#pragma once

#include "Result.h"

#include <QString>

#include <optional>

namespace ms {

class MotionDatabase;

// Where the clips of a database get their labels in the window: a label pattern per database
// folder (LabelRule: a regular expression on the file name whose group "label", or first
// group, is the label; files it does not match fall back to a sidecar clip.json), kept in
// QSettings. A folder without one keeps the pattern its index was built with (by
// motionsketch-cli index --label-pattern, say), so that opening it indexes nothing again.
class DatabaseLabels
{
public:
    // The pattern for folder: the user's, else the index's, else empty (sidecars only).
    static QString pattern(const QString &folder);
    static void setPattern(const QString &folder, const QString &pattern);

    // For a folder whose clips have no label and for which no one chose a pattern (in Settings,
    // or for its index), a pattern read off its file names (LabelSuggestion), made the folder's
    // own as if chosen in Settings, where it can be changed; the pattern, or nothing.
    static std::optional<QString> adoptSuggestion(const MotionDatabase &database);

    // What a pattern would make of a database's clips, for the settings to show as it is typed.
    struct Preview
    {
        QString error; // the pattern's, when it is not a valid regular expression
        int labeled = 0;
        int total = 0;
        QString exampleName, exampleLabel; // a clip that gets a label, and the label
    };
    static Preview preview(const QString &pattern, const MotionDatabase &database);

    // Labels the indexed clips of folder again with its pattern, reading no motion file; the
    // number labelled. Fails when the folder has to be indexed again instead.
    static Result<int> relabel(const QString &folder);
};

} // namespace ms
