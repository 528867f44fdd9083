#include "SketchCommands.h"

#include "SketchCanvas.h"

#include <algorithm>

namespace ms {

SketchCommand::SketchCommand(SketchCanvas *canvas, const QString &text)
    : m_canvas(canvas), m_keyframe(canvas->keyframeKey())
{
    setText(text);
}

void SketchCommand::edit(const std::function<void(SketchKeyframe &)> &change)
{
    if (!m_canvas)
        return;
    if (m_canvas->m_showKeyframe && m_canvas->keyframeKey() != m_keyframe)
        m_canvas->m_showKeyframe(m_keyframe);
    m_canvas->edit(change);
}

// SketchCommand::tr, spelt out: lupdate does not give a subclass its base's
// Q_DECLARE_TR_FUNCTIONS context, and would file these strings under the subclass.
AddStrokeCommand::AddStrokeCommand(SketchCanvas *canvas, Stroke stroke)
    : SketchCommand(canvas, SketchCommand::tr("Draw stroke")), m_stroke(std::move(stroke))
{
}

void AddStrokeCommand::redo()
{
    edit([this](SketchKeyframe &k) { k.strokes.push_back(m_stroke); });
}

void AddStrokeCommand::undo()
{
    edit([](SketchKeyframe &k) {
        if (!k.strokes.empty())
            k.strokes.pop_back();
    });
}

EraseStrokeCommand::EraseStrokeCommand(SketchCanvas *canvas, int index, Stroke stroke)
    : SketchCommand(canvas, SketchCommand::tr("Erase stroke")), m_index(index),
      m_stroke(std::move(stroke))
{
}

void EraseStrokeCommand::redo()
{
    edit([this](SketchKeyframe &k) {
        if (m_index < int(k.strokes.size()))
            k.strokes.erase(k.strokes.begin() + m_index);
    });
}

void EraseStrokeCommand::undo()
{
    edit([this](SketchKeyframe &k) {
        k.strokes.insert(k.strokes.begin() + std::min(m_index, int(k.strokes.size())), m_stroke);
    });
}

ClearSketchCommand::ClearSketchCommand(SketchCanvas *canvas, SketchKeyframe before)
    : SketchCommand(canvas, SketchCommand::tr("Clear drawing")), m_before(std::move(before))
{
}

void ClearSketchCommand::redo()
{
    edit([](SketchKeyframe &k) {
        k.strokes.clear();
        k.joints.reset();
    });
}

void ClearSketchCommand::undo()
{
    // The keyframe's time belongs to the storyboard, not to the drawing: leave it.
    edit([this](SketchKeyframe &k) {
        k.strokes = m_before.strokes;
        k.joints = m_before.joints;
    });
}

SetJointsCommand::SetJointsCommand(SketchCanvas *canvas, const QString &text,
                                   std::optional<SketchJoints> before,
                                   std::optional<SketchJoints> after)
    : SketchCommand(canvas, text), m_before(before), m_after(after)
{
}

void SetJointsCommand::redo()
{
    edit([this](SketchKeyframe &k) { k.joints = m_after; });
}

void SetJointsCommand::undo()
{
    edit([this](SketchKeyframe &k) { k.joints = m_before; });
}

ReplaceDrawingCommand::ReplaceDrawingCommand(SketchCanvas *canvas, const QString &text,
                                             SketchKeyframe before, SketchKeyframe after)
    : SketchCommand(canvas, text), m_before(std::move(before)), m_after(std::move(after))
{
}

void ReplaceDrawingCommand::redo()
{
    edit([this](SketchKeyframe &k) {
        k.strokes = m_after.strokes;
        k.joints = m_after.joints;
    });
}

void ReplaceDrawingCommand::undo()
{
    edit([this](SketchKeyframe &k) {
        k.strokes = m_before.strokes;
        k.joints = m_before.joints;
    });
}

} // namespace ms
