#pragma once

// What the retrieval benchmarks share: the label merging and the ranking scores.

#include <QMap>
#include <QString>

#include <algorithm>
#include <vector>

namespace ms {

// Labels that mean the same across the two Bandai Namco datasets, and mirror-image variants.
inline QString mergedLabel(const QString &label)
{
    static const QMap<QString, QString> map = {
        {u"dash"_qs, u"run"_qs},
        {u"bye"_qs, u"wave"_qs},
        {u"byebye"_qs, u"wave"_qs},
        {u"wave-both-hand"_qs, u"wave"_qs},
        {u"wave-left-hand"_qs, u"wave"_qs},
        {u"wave-right-hand"_qs, u"wave"_qs},
        {u"walk-left"_qs, u"walk-side"_qs},
        {u"walk-right"_qs, u"walk-side"_qs},
        {u"walk-turn-left"_qs, u"walk-turn"_qs},
        {u"walk-turn-right"_qs, u"walk-turn"_qs},
        {u"raise-up-left-hand"_qs, u"raise-up-one-hand"_qs},
        {u"raise-up-right-hand"_qs, u"raise-up-one-hand"_qs},
    };
    return map.value(label, label);
}

// Precision at 1, 5 and 10 and average precision, summed over queries.
struct RankingScores
{
    double p1 = 0, p5 = 0, p10 = 0, ap = 0;
    int queries = 0;

    // relevant: for each ranked result, whether it has the query's label.
    void add(const std::vector<bool> &relevant)
    {
        const int total = int(std::count(relevant.begin(), relevant.end(), true));
        auto precision = [&](int k) {
            int hits = 0;
            for (int i = 0; i < k && i < int(relevant.size()); ++i)
                hits += relevant[size_t(i)];
            return double(hits) / k;
        };
        p1 += precision(1);
        p5 += precision(5);
        p10 += precision(10);
        double sum = 0;
        int hits = 0;
        for (int i = 0; i < int(relevant.size()); ++i)
            if (relevant[size_t(i)])
                sum += double(++hits) / (i + 1);
        ap += total ? sum / total : 0;
        ++queries;
    }
};

} // namespace ms
