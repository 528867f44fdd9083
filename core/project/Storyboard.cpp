#include "project/Storyboard.h"

#include <algorithm>
#include <cmath>

namespace ms {

Storyboard::Storyboard(QObject *parent) : QObject(parent)
{
    reset({});
}

int Storyboard::indexOf(int key) const
{
    const auto it = std::find(m_keys.begin(), m_keys.end(), key);
    return it == m_keys.end() ? -1 : int(it - m_keys.begin());
}

bool Storyboard::startsSegment(int index) const
{
    return index > 0 && index < int(m_segmentStarts.size()) && m_segmentStarts[size_t(index)];
}

void Storyboard::reset(Sketch sketch)
{
    m_sketch = std::move(sketch);
    if (m_sketch.keyframes.empty())
        m_sketch.keyframes.emplace_back();
    m_keys.clear();
    for (size_t k = 0; k < m_sketch.keyframes.size(); ++k)
        m_keys.push_back(m_nextKey++);
    m_pins.clear();
    for (const FloorPath::Pin &pin : m_sketch.path.pins)
        if (pin.keyframe >= 0 && pin.keyframe < size())
            m_pins.push_back({m_keys[size_t(pin.keyframe)], pin.at});
    // Segments that follow each other from the first keyframe become segment starts; other
    // layouts (a file's own) are kept as they are until the user changes them.
    m_segmentStarts.assign(m_sketch.keyframes.size(), 0);
    int next = 0;
    bool contiguous = !m_sketch.segments.empty();
    for (const std::vector<int> &segment : m_sketch.segments) {
        for (int k : segment)
            contiguous = contiguous && k == next++;
        if (contiguous && !segment.empty() && segment.front() > 0)
            m_segmentStarts[size_t(segment.front())] = 1;
    }
    m_ownSegmentLayout = !m_sketch.segments.empty() && !contiguous;
    emit wasReset();
}

void Storyboard::editDrawing(int key, const auto &change)
{
    const int index = indexOf(key);
    if (index < 0)
        return;
    change(m_sketch.keyframes[size_t(index)]);
    emit drawingChanged(index);
    emit changed();
}

void Storyboard::addStroke(int key, Stroke stroke)
{
    editDrawing(key, [&](SketchKeyframe &k) { k.strokes.push_back(std::move(stroke)); });
}

void Storyboard::insertStroke(int key, int index, Stroke stroke)
{
    editDrawing(key, [&](SketchKeyframe &k) {
        k.strokes.insert(k.strokes.begin() + std::clamp(index, 0, int(k.strokes.size())),
                         std::move(stroke));
    });
}

void Storyboard::removeStroke(int key, int index)
{
    editDrawing(key, [&](SketchKeyframe &k) {
        if (index >= 0 && index < int(k.strokes.size()))
            k.strokes.erase(k.strokes.begin() + index);
    });
}

void Storyboard::setJoints(int key, std::optional<SketchJoints> joints)
{
    editDrawing(key, [&](SketchKeyframe &k) { k.joints = std::move(joints); });
}

void Storyboard::setAnyLimbs(int key, AnyLimbs limbs)
{
    editDrawing(key, [&](SketchKeyframe &k) { k.anyLimbs = limbs; });
}

void Storyboard::setTrails(int key, std::vector<Trail> trails)
{
    editDrawing(key, [&](SketchKeyframe &k) { k.trails = std::move(trails); });
}

void Storyboard::setDrawing(int key, std::vector<Stroke> strokes,
                            std::optional<SketchJoints> joints, std::vector<Trail> trails)
{
    editDrawing(key, [&](SketchKeyframe &k) {
        k.strokes = std::move(strokes);
        k.joints = std::move(joints);
        k.trails = std::move(trails);
    });
}

void Storyboard::updateSegments()
{
    m_segmentStarts.resize(m_sketch.keyframes.size(), 0);
    m_sketch.segments.clear();
    if (std::none_of(m_segmentStarts.begin(), m_segmentStarts.end(), [](char c) { return c; }))
        return;
    m_sketch.segments.emplace_back();
    for (int k = 0; k < size(); ++k) {
        if (startsSegment(k))
            m_sketch.segments.emplace_back();
        m_sketch.segments.back().push_back(k);
    }
}

void Storyboard::placePins()
{
    m_sketch.path.pins.clear();
    for (const auto &[key, at] : m_pins)
        if (const int index = indexOf(key); index >= 0)
            m_sketch.path.pins.push_back({index, at});
}

void Storyboard::laidOut(int focus)
{
    placePins();
    emit layoutChanged(std::clamp(focus, 0, size() - 1));
    emit changed();
}

void Storyboard::setRoute(std::vector<Eigen::Vector2d> points)
{
    if (points == m_sketch.path.points)
        return;
    m_sketch.path.points = std::move(points);
    emit routeChanged();
    emit changed();
}

void Storyboard::setPin(int key, std::optional<double> at)
{
    if (at && !std::isfinite(*at))
        return;
    std::erase_if(m_pins, [key](const auto &pin) { return pin.first == key; });
    if (at)
        m_pins.push_back({key, std::clamp(*at, 0.0, 1.0)});
    placePins();
    emit routeChanged();
    emit changed();
}

void Storyboard::setPinsByKey(std::vector<std::pair<int, double>> pins)
{
    m_pins = std::move(pins);
    placePins();
    emit routeChanged();
    emit changed();
}

std::optional<double> Storyboard::pinOf(int key) const
{
    for (const auto &[k, at] : m_pins)
        if (k == key)
            return at;
    return std::nullopt;
}

void Storyboard::insertKeyframe(int index, SketchKeyframe keyframe, int key, bool startsSegment,
                                const std::vector<std::vector<int>> *ownLayout)
{
    index = std::clamp(index, 0, size());
    m_sketch.keyframes.insert(m_sketch.keyframes.begin() + index, std::move(keyframe));
    m_keys.insert(m_keys.begin() + index, key);
    m_segmentStarts.insert(m_segmentStarts.begin() + index, startsSegment ? 1 : 0);
    if (ownLayout && !ownLayout->empty()) {
        m_sketch.segments = *ownLayout;
        m_ownSegmentLayout = true;
    } else if (m_ownSegmentLayout && !m_sketch.segments.empty()) {
        // In a file's own layout the new keyframe joins the segment of the one before it.
        std::vector<int> *joined = &m_sketch.segments.front();
        for (std::vector<int> &segment : m_sketch.segments) {
            for (int &k : segment) {
                if (k == index - 1)
                    joined = &segment;
                k += k >= index;
            }
        }
        joined->insert(std::upper_bound(joined->begin(), joined->end(), index), index);
    } else {
        updateSegments();
    }
    laidOut(index);
}

void Storyboard::removeKeyframe(int index)
{
    if (size() <= 1 || index < 0 || index >= size())
        return;
    m_sketch.keyframes.erase(m_sketch.keyframes.begin() + index);
    m_keys.erase(m_keys.begin() + index);
    m_segmentStarts.erase(m_segmentStarts.begin() + index);
    if (m_ownSegmentLayout) {
        for (std::vector<int> &segment : m_sketch.segments) {
            std::erase(segment, index);
            for (int &k : segment)
                k -= k > index;
        }
        // A segment left without keyframes is no segment.
        std::erase_if(m_sketch.segments, [](const std::vector<int> &s) { return s.empty(); });
        m_ownSegmentLayout = !m_sketch.segments.empty();
    } else {
        updateSegments();
    }
    laidOut(index);
}

void Storyboard::setTime(int key, double time)
{
    const int index = indexOf(key);
    if (index < 0)
        return;
    m_sketch.keyframes[size_t(index)].time = time;
    // Sorted by time, ties kept in their order; drawings, keys and segment starts move with
    // their keyframes.
    std::vector<int> order(m_sketch.keyframes.size());
    for (size_t k = 0; k < order.size(); ++k)
        order[k] = int(k);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return m_sketch.keyframes[size_t(a)].time < m_sketch.keyframes[size_t(b)].time;
    });
    std::vector<SketchKeyframe> keyframes;
    std::vector<int> keys;
    std::vector<char> starts;
    std::vector<int> placeOf(order.size());
    for (int k : order) {
        placeOf[size_t(k)] = int(keyframes.size());
        keyframes.push_back(std::move(m_sketch.keyframes[size_t(k)]));
        keys.push_back(m_keys[size_t(k)]);
        starts.push_back(m_segmentStarts[size_t(k)]);
    }
    // A segment's first keyframe moved before all others: the segment now starts with the
    // keyframe after it, rather than vanishing into the first.
    if (starts.size() > 1 && starts[0]) {
        starts[0] = 0;
        starts[1] = 1;
    }
    m_sketch.keyframes = std::move(keyframes);
    m_keys = std::move(keys);
    m_segmentStarts = std::move(starts);
    if (m_ownSegmentLayout) {
        // The file's own layout keeps its keyframes wherever they now sit.
        for (std::vector<int> &segment : m_sketch.segments) {
            for (int &k : segment)
                k = placeOf[size_t(k)];
            std::sort(segment.begin(), segment.end());
        }
    } else {
        updateSegments();
    }
    laidOut(placeOf[size_t(index)]);
}

void Storyboard::setSegmentStart(int key, bool starts)
{
    const int index = indexOf(key);
    if (index <= 0)
        return;
    m_segmentStarts[size_t(index)] = starts;
    m_ownSegmentLayout = false;
    updateSegments();
    laidOut(index);
}

} // namespace ms
