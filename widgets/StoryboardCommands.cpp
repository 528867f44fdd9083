#include "StoryboardCommands.h"

#include "project/Storyboard.h"

#include <QUndoStack>

#include <memory>
#include <utility>

namespace ms {

void StoryboardCommand::apply(QUndoStack *stack, QUndoCommand *command)
{
    if (stack) {
        stack->push(command); // runs redo()
        return;
    }
    std::unique_ptr<QUndoCommand> owned(command);
    owned->redo();
}

StoryboardCommand::StoryboardCommand(Storyboard *storyboard, int key, Text text)
    : TranslatedCommand(std::move(text)), m_storyboard(storyboard), m_key(key)
{
}

namespace {

const SketchKeyframe *keyframeOf(const Storyboard *storyboard, int key)
{
    const int index = storyboard ? storyboard->indexOf(key) : -1;
    return index < 0 ? nullptr : &storyboard->keyframe(index);
}

} // namespace

// StoryboardCommand::tr, spelt out: lupdate does not give a subclass its base's
// Q_DECLARE_TR_FUNCTIONS context, and would file these strings under the subclass.
AddStrokeCommand::AddStrokeCommand(Storyboard *storyboard, int key, Stroke stroke)
    : StoryboardCommand(storyboard, key, [] { return StoryboardCommand::tr("Draw stroke"); }),
      m_stroke(std::move(stroke))
{
}

void AddStrokeCommand::redo()
{
    if (storyboard())
        storyboard()->addStroke(key(), m_stroke);
}

void AddStrokeCommand::undo()
{
    if (const SketchKeyframe *k = keyframeOf(storyboard(), key()); k && !k->strokes.empty())
        storyboard()->removeStroke(key(), int(k->strokes.size()) - 1);
}

EraseStrokeCommand::EraseStrokeCommand(Storyboard *storyboard, int key, int index)
    : StoryboardCommand(storyboard, key, [] { return StoryboardCommand::tr("Erase stroke"); }),
      m_index(index)
{
    if (const SketchKeyframe *k = keyframeOf(storyboard, key);
        k && index >= 0 && index < int(k->strokes.size()))
        m_stroke = k->strokes[size_t(index)];
}

void EraseStrokeCommand::redo()
{
    if (storyboard())
        storyboard()->removeStroke(key(), m_index);
}

void EraseStrokeCommand::undo()
{
    if (storyboard())
        storyboard()->insertStroke(key(), m_index, m_stroke);
}

SetDrawingCommand::SetDrawingCommand(Storyboard *storyboard, int key, Text text,
                                     SketchKeyframe after)
    : StoryboardCommand(storyboard, key, std::move(text)), m_after(std::move(after))
{
    if (const SketchKeyframe *k = keyframeOf(storyboard, key))
        m_before = *k;
}

void SetDrawingCommand::redo()
{
    if (storyboard())
        storyboard()->setDrawing(key(), m_after.strokes, m_after.joints, m_after.trails);
}

void SetDrawingCommand::undo()
{
    if (storyboard())
        storyboard()->setDrawing(key(), m_before.strokes, m_before.joints, m_before.trails);
}

SetJointsCommand::SetJointsCommand(Storyboard *storyboard, int key, Text text,
                                   std::optional<SketchJoints> after,
                                   std::optional<AnyLimbs> anyLimbs)
    : StoryboardCommand(storyboard, key, std::move(text)), m_after(std::move(after)),
      m_anyAfter(anyLimbs)
{
    if (const SketchKeyframe *k = keyframeOf(storyboard, key)) {
        m_before = k->joints;
        m_anyBefore = k->anyLimbs;
    }
}

void SetJointsCommand::redo()
{
    if (!storyboard())
        return;
    if (m_anyAfter)
        storyboard()->setAnyLimbs(key(), *m_anyAfter);
    storyboard()->setJoints(key(), m_after);
}

void SetJointsCommand::undo()
{
    if (!storyboard())
        return;
    storyboard()->setJoints(key(), m_before);
    if (m_anyAfter)
        storyboard()->setAnyLimbs(key(), m_anyBefore);
}

SetAnyLimbsCommand::SetAnyLimbsCommand(Storyboard *storyboard, int key, Text text, AnyLimbs after)
    : StoryboardCommand(storyboard, key, std::move(text)), m_after(after)
{
    if (const SketchKeyframe *k = keyframeOf(storyboard, key))
        m_before = k->anyLimbs;
}

void SetAnyLimbsCommand::redo()
{
    if (storyboard())
        storyboard()->setAnyLimbs(key(), m_after);
}

void SetAnyLimbsCommand::undo()
{
    if (storyboard())
        storyboard()->setAnyLimbs(key(), m_before);
}

SetTrailsCommand::SetTrailsCommand(Storyboard *storyboard, int key, Text text,
                                   std::vector<Trail> after)
    : StoryboardCommand(storyboard, key, std::move(text)), m_after(std::move(after))
{
    if (const SketchKeyframe *k = keyframeOf(storyboard, key))
        m_before = k->trails;
}

void SetTrailsCommand::redo()
{
    if (storyboard())
        storyboard()->setTrails(key(), m_after);
}

void SetTrailsCommand::undo()
{
    if (storyboard())
        storyboard()->setTrails(key(), m_before);
}

KeyframeCommand::KeyframeCommand(Storyboard *storyboard, int index, SketchKeyframe keyframe,
                                 Text text)
    : StoryboardCommand(storyboard, storyboard->newKey(), std::move(text)), m_adds(true),
      m_index(index), m_keyframe(std::move(keyframe))
{
}

KeyframeCommand::KeyframeCommand(Storyboard *storyboard, int index, Text text)
    : StoryboardCommand(storyboard, storyboard->keyAt(index), std::move(text)), m_adds(false),
      m_index(index)
{
}

void KeyframeCommand::put()
{
    if (storyboard())
        storyboard()->insertKeyframe(m_index, m_keyframe, key(), m_starts, &m_ownLayout);
}

void KeyframeCommand::take()
{
    Storyboard *board = storyboard();
    const int index = board ? board->indexOf(key()) : -1;
    if (index < 0)
        return;
    m_index = index;
    m_keyframe = board->keyframe(index);
    m_starts = board->startsSegment(index);
    m_ownLayout =
        board->hasOwnLayout() ? board->sketch().segments : std::vector<std::vector<int>>();
    board->removeKeyframe(index);
}

RetimeCommand::RetimeCommand(Storyboard *storyboard, int key, double to)
    : StoryboardCommand(storyboard, key,
                        [] { return StoryboardCommand::tr("Move keyframe in time"); }),
      m_from(to), m_to(to)
{
    if (const SketchKeyframe *k = keyframeOf(storyboard, key))
        m_from = k->time;
}

void RetimeCommand::redo()
{
    if (storyboard())
        storyboard()->setTime(key(), m_to);
}

void RetimeCommand::undo()
{
    if (storyboard())
        storyboard()->setTime(key(), m_from);
}

bool RetimeCommand::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const RetimeCommand *>(other);
    if (o->key() != key())
        return false;
    m_to = o->m_to;
    return true;
}

SegmentStartCommand::SegmentStartCommand(Storyboard *storyboard, int key, bool starts)
    : StoryboardCommand(storyboard, key,
                        [starts] {
                            return starts ? StoryboardCommand::tr("Start a segment")
                                          : StoryboardCommand::tr("Join the segment before");
                        }),
      m_starts(starts)
{
}

void SegmentStartCommand::redo()
{
    if (storyboard())
        storyboard()->setSegmentStart(key(), m_starts);
}

void SegmentStartCommand::undo()
{
    if (storyboard())
        storyboard()->setSegmentStart(key(), !m_starts);
}

RouteCommand::RouteCommand(Storyboard *storyboard, std::vector<Eigen::Vector2d> after)
    : StoryboardCommand(storyboard, -1,
                        [cleared = after.empty()] {
                            return cleared ? StoryboardCommand::tr("Clear the route")
                                           : StoryboardCommand::tr("Draw the route");
                        }),
      m_after(std::move(after))
{
    if (storyboard) {
        m_before = storyboard->sketch().path.points;
        m_pinsBefore = storyboard->pinsByKey();
    }
}

void RouteCommand::redo()
{
    if (!storyboard())
        return;
    storyboard()->setRoute(m_after);
    if (m_after.empty())
        storyboard()->setPinsByKey({});
}

void RouteCommand::undo()
{
    if (!storyboard())
        return;
    storyboard()->setRoute(m_before);
    storyboard()->setPinsByKey(m_pinsBefore);
}

PinCommand::PinCommand(Storyboard *storyboard, int key, std::optional<double> at)
    : StoryboardCommand(storyboard, key,
                        [pins = at.has_value()] {
                            return pins ? StoryboardCommand::tr("Pin the keyframe to the route")
                                        : StoryboardCommand::tr("Unpin the keyframe");
                        }),
      m_before(storyboard ? storyboard->pinOf(key) : std::nullopt), m_after(at)
{
}

void PinCommand::redo()
{
    if (storyboard())
        storyboard()->setPin(key(), m_after);
}

void PinCommand::undo()
{
    if (storyboard())
        storyboard()->setPin(key(), m_before);
}

} // namespace ms
