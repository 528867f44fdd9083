#pragma once

#include <QString>
#include <QStringList>

#include <optional>

namespace ms {

class MotionDatabase;

// A label pattern (see LabelRule) read off a library's own file names, for a folder indexed
// without one. The names are split into words at one separator (_, else -, space or .); the
// label is the leftmost word that is letters (joined inside by other punctuation) in nearly
// every name and takes more than one value, few enough that each names several files: Bandai
// Namco's dataset-1_walk-turn-left_normal_001 gives "walk-turn-left", run_fast_03 "run". The
// words before it are spelled out where they differ only in their numbers, so that the
// pattern reads as the names do: ^dataset\-\d+_(?<label>[^_]+).
class LabelSuggestion
{
public:
    // names: the files' base names, each once. Nothing when no word fits, or for fewer than
    // four names.
    static std::optional<QString> patternFor(const QStringList &names);
    // The same for a database's files.
    static std::optional<QString> patternFor(const MotionDatabase &database);
    // ...and nothing when one of its clips has a label already (from a sidecar, say).
    static std::optional<QString> forUnlabelled(const MotionDatabase &database);
};

} // namespace ms
