#include "sketch/SketchCensus.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QString>

#include <algorithm>
#include <vector>

namespace ms {

namespace {

// Where a container sits, as far as the census cares: on the way from the root to a stroke's
// points, or elsewhere.
enum class Place : unsigned char { Other, Root, Keyframes, Keyframe, Strokes, Stroke, Points };

struct Frame
{
    Place place = Place::Other;
    bool object = false;
};

bool isDelimiter(char c)
{
    switch (c) {
    case ',':
    case ':':
    case '[':
    case ']':
    case '{':
    case '}':
    case '"':
    case ' ':
    case '\t':
    case '\n':
    case '\r':
        return true;
    default:
        return false;
    }
}

QString decodedKey(const char *begin, const char *end)
{
    const QByteArray raw(begin, end - begin);
    if (!raw.contains('\\'))
        return QString::fromUtf8(raw);
    // Escaped keys ("po\u0069nts") are legal JSON and must count like plain ones, or they
    // would smuggle points past the census.
    const QJsonDocument doc = QJsonDocument::fromJson("[\"" + raw + "\"]");
    return doc.array().at(0).toString();
}

} // namespace

SketchCensus SketchCensus::of(const QByteArray &json)
{
    // The points list is the sixth container down; deeper levels are only counted, not
    // remembered, so that "[[[[..." cannot grow the stack.
    constexpr size_t kTracked = 8;
    SketchCensus census;
    std::vector<Frame> stack;
    stack.reserve(kTracked);
    qint64 untracked = 0;
    QString key;
    bool expectKey = false;

    auto top = [&]() -> Place {
        return untracked > 0 || stack.empty() ? Place::Other : stack.back().place;
    };
    auto value = [&]() {
        ++census.values;
        if (top() == Place::Points)
            ++census.points;
    };
    auto open = [&](bool object) {
        value();
        Place place = Place::Other;
        const Place parent = top();
        if (stack.empty() && untracked == 0 && object)
            place = Place::Root;
        else if (parent == Place::Root && !object && key == u"keyframes"_qs)
            place = Place::Keyframes;
        else if (parent == Place::Keyframes && object)
            place = Place::Keyframe;
        else if (parent == Place::Keyframe && !object && key == u"strokes"_qs)
            place = Place::Strokes;
        else if (parent == Place::Strokes && object)
            place = Place::Stroke;
        else if (parent == Place::Stroke && !object && key == u"points"_qs)
            place = Place::Points;
        if (untracked > 0 || stack.size() >= kTracked)
            ++untracked;
        else
            stack.push_back({place, object});
        expectKey = object;
    };
    auto close = [&]() {
        if (untracked > 0)
            --untracked;
        else if (!stack.empty())
            stack.pop_back();
        expectKey = false;
    };
    auto inObject = [&]() { return untracked == 0 && !stack.empty() && stack.back().object; };

    const qsizetype n = json.size();
    qsizetype i = 0;
    while (i < n) {
        const char c = json[i];
        if (c == '"') {
            const qsizetype begin = ++i;
            while (i < n && json[i] != '"')
                i += json[i] == '\\' ? 2 : 1;
            i = std::min(i, n);
            if (expectKey && inObject())
                key = decodedKey(json.constData() + begin, json.constData() + i);
            else
                value();
            ++i;
            continue;
        }
        switch (c) {
        case '{':
        case '[':
            open(c == '{');
            break;
        case '}':
        case ']':
            close();
            break;
        case ',':
            expectKey = inObject();
            break;
        case ':':
            expectKey = false;
            break;
        case ' ':
        case '\t':
        case '\n':
        case '\r':
            break;
        default:
            value();
            while (i < n && !isDelimiter(json[i]))
                ++i;
            continue;
        }
        ++i;
    }
    return census;
}

} // namespace ms
