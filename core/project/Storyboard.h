#pragma once

#include "sketch/Sketch.h"

#include <QObject>

#include <optional>
#include <vector>

namespace ms {

// The storyboard as the document holds it: the sketch's keyframes in the order of their
// times, the drawing of each, and where segments start. Views draw it and redraw from its
// signals; the undo commands (widgets/StoryboardCommands) are the only ones that edit it, so
// that one history holds every edit. Each keyframe has a key that stays with it whatever its
// place, and the commands name keyframes by it: a keyframe moved in time or removed and put
// back keeps its history.
//
// Segments are kept as segment starts (the keyframe that begins each segment after the first)
// while they are consecutive runs of keyframes, which is what the storyboard's "New segment"
// makes. A file's own layout (segments that are not runs, e.g. {0, 2} and {1, 3, 4}) is kept
// as it is, its keyframes followed through moves in time, until the user changes a segment
// start.
class Storyboard : public QObject
{
    Q_OBJECT
public:
    explicit Storyboard(QObject *parent = nullptr);

    // Never without a keyframe: an empty sketch becomes one empty keyframe at 0 s.
    const Sketch &sketch() const { return m_sketch; }
    int size() const { return int(m_sketch.keyframes.size()); }
    const SketchKeyframe &keyframe(int index) const { return m_sketch.keyframes[size_t(index)]; }
    int keyAt(int index) const { return m_keys[size_t(index)]; }
    // -1 when no keyframe has the key (removed).
    int indexOf(int key) const;
    // A key no keyframe has had yet, for a keyframe about to be added.
    int newKey() { return m_nextKey++; }
    bool startsSegment(int index) const;
    // Per keyframe: whether a segment starts there.
    const std::vector<char> &segmentStarts() const { return m_segmentStarts; }

    // Replaces the whole storyboard (a file opened, a new project): new keys; reset().
    void reset(Sketch sketch);

    // Edits of one keyframe's drawing, found by its key (nothing happens for a key that is
    // gone); each is followed by drawingChanged().
    void addStroke(int key, Stroke stroke);
    void insertStroke(int key, int index, Stroke stroke);
    void removeStroke(int key, int index);
    void setJoints(int key, std::optional<SketchJoints> joints);
    void setAnyLimbs(int key, AnyLimbs limbs);
    void setTrails(int key, std::vector<Trail> trails);
    // Strokes, placed joints and trails together; the keyframe's time stays.
    void setDrawing(int key, std::vector<Stroke> strokes, std::optional<SketchJoints> joints,
                    std::vector<Trail> trails);

    // Edits of the storyboard's layout; each is followed by layoutChanged().
    // keyframe put at index (clamped), with its key and whether a segment starts there. In a
    // file's own layout it joins the segment of the keyframe before it, or the segments become
    // ownLayout when given (a removal undone: the layout before it).
    void insertKeyframe(int index, SketchKeyframe keyframe, int key, bool startsSegment,
                        const std::vector<std::vector<int>> *ownLayout = nullptr);
    // Whether the segments are a file's own layout rather than segment starts.
    bool hasOwnLayout() const { return m_ownSegmentLayout; }
    // The last keyframe is never removed.
    void removeKeyframe(int index);
    // The keyframe's new time; keyframes are put back in the order of their times, each with
    // its drawing, key and segment start.
    void setTime(int key, double time);
    void setSegmentStart(int key, bool starts);

    // Edits of the route on the floor (Sketch::path); each is followed by routeChanged(). A new
    // route keeps the pins where they are along it (as shares of its length).
    void setRoute(std::vector<Eigen::Vector2d> points);
    // The keyframe with the key pinned `at` (0..1) along the route, or unpinned (nullopt).
    void setPin(int key, std::optional<double> at);
    std::optional<double> pinOf(int key) const;
    // Every pin as (keyframe key, share along the route), and all of them set at once.
    const std::vector<std::pair<int, double>> &pinsByKey() const { return m_pins; }
    void setPinsByKey(std::vector<std::pair<int, double>> pins);

signals:
    void drawingChanged(int index);
    // Keyframes added, removed, moved in time, or a segment start changed; focus is the index
    // of the keyframe the edit was about (where a removed one was), for the views to show.
    void layoutChanged(int focus);
    // The route or its pins changed.
    void routeChanged();
    // After every edit above (not reset): the sketch is not what it was.
    void changed();
    // reset() put another storyboard in place.
    void wasReset();

private:
    // segments from the segment starts (none: the whole sketch is one segment).
    void updateSegments();
    void editDrawing(int key, const auto &change);
    void laidOut(int focus);
    // The sketch's pins from m_pins, by the keyframes' places now.
    void placePins();

    Sketch m_sketch;
    std::vector<int> m_keys;
    std::vector<char> m_segmentStarts;
    bool m_ownSegmentLayout = false;
    int m_nextKey = 0;
    // The floor route's pins by keyframe key, so that they stay with their keyframes as these
    // are added, removed and moved in time (and come back with a removal undone).
    std::vector<std::pair<int, double>> m_pins;
};

} // namespace ms
