#pragma once

#include <QByteArray>

#include <random>

namespace ms::test {

// One to four cheap edits of a JSON text, of the kinds that break parsers: a byte replaced by
// a JSON token or by anything, a few bytes deleted, a piece of the text repeated elsewhere.
// The tests of each file format run a few thousand of these; the fuzz targets go on from there.
inline QByteArray mutatedJson(QByteArray json, std::mt19937 &random)
{
    static const char tokens[] = "[]{},:\"0123456789.-e \\nul";
    const int edits = 1 + int(random() % 4);
    for (int e = 0; e < edits && !json.isEmpty(); ++e) {
        const qsizetype at = qsizetype(random() % json.size());
        switch (random() % 4) {
        case 0:
            json[at] = tokens[random() % (sizeof tokens - 1)];
            break;
        case 1:
            json.remove(at, 1 + qsizetype(random() % 8));
            break;
        case 2:
            json.insert(at, json.mid(qsizetype(random() % json.size()), 12));
            break;
        default:
            json[at] = char(random() % 256);
            break;
        }
    }
    return json;
}

} // namespace ms::test
