#pragma once

#include "search/Matcher.h"
#include "search/SearchResult.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QSet>
#include <QString>

#include <atomic>
#include <functional>
#include <vector>

namespace ms {

class MotionDatabase;
struct DatabaseMotion;

struct SearchOptions
{
    int top = 10;
    QSet<QString> exclude; // database-relative paths left out (leave-one-out evaluation)
    // Optional: only motions it accepts are scored (searching within one dataset, ...).
    std::function<bool(const DatabaseMotion &)> accept;
    MatchCosts costs;
    int threads = 0; // 0: every core
    // Up to this many non-overlapping matched spans per motion, each its own result (a long
    // take where the query happens more than once).
    int spansPerMotion = 1;
    // The distance kernel; the best the CPU has unless a test or benchmark compares them.
    FeatureDistance::Kernel kernel = FeatureDistance::bestKernel();
};

// Scores every motion of a database against a query, in parallel, and returns the best
// `top`, cheapest first. cancel, polled between blocks of motions, abandons the search (the
// result is then empty) so that a newer query can take the cores.
class SearchEngine
{
public:
    static std::vector<SearchResult> search(const MotionDatabase &database, const Query &query,
                                            const SearchOptions &options = {},
                                            const std::atomic<bool> *cancel = nullptr);

    // The "results" array of DESIGN.md's search JSON.
    static QJsonArray toJson(const MotionDatabase &database,
                             const std::vector<SearchResult> &results);
};

} // namespace ms
