#pragma once

#include "sketch/Sketch.h"

#include <QCoreApplication>
#include <QPointer>
#include <QUndoCommand>

#include <functional>
#include <optional>

namespace ms {

class SketchCanvas;

// The undo steps of a SketchCanvas: one per stroke drawn or erased, per clear and per joint
// correction. None merges with another, so undo walks back stroke by stroke. Each belongs to
// the keyframe the canvas showed when it was made (its key), and brings that keyframe back onto
// the canvas before it acts. A command whose canvas is gone does nothing.
class SketchCommand : public QUndoCommand
{
    Q_DECLARE_TR_FUNCTIONS(SketchCommand)
protected:
    SketchCommand(SketchCanvas *canvas, const QString &text);
    void edit(const std::function<void(SketchKeyframe &)> &change);

private:
    QPointer<SketchCanvas> m_canvas;
    int m_keyframe;
};

class AddStrokeCommand : public SketchCommand
{
public:
    AddStrokeCommand(SketchCanvas *canvas, Stroke stroke);
    void redo() override;
    void undo() override;

private:
    Stroke m_stroke;
};

class EraseStrokeCommand : public SketchCommand
{
public:
    EraseStrokeCommand(SketchCanvas *canvas, int index, Stroke stroke);
    void redo() override;
    void undo() override;

private:
    int m_index;
    Stroke m_stroke;
};

class ClearSketchCommand : public SketchCommand
{
public:
    explicit ClearSketchCommand(SketchCanvas *canvas, SketchKeyframe before);
    void redo() override;
    void undo() override;

private:
    SketchKeyframe m_before;
};

// Placing joints by hand (after) or going back to the recognised ones (nullopt).
class SetJointsCommand : public SketchCommand
{
public:
    SetJointsCommand(SketchCanvas *canvas, const QString &text, std::optional<SketchJoints> before,
                     std::optional<SketchJoints> after);
    void redo() override;
    void undo() override;

private:
    std::optional<SketchJoints> m_before, m_after;
};

// The whole drawing replaced (a clip's pose dropped on the keyframe): strokes and joints.
class ReplaceDrawingCommand : public SketchCommand
{
public:
    ReplaceDrawingCommand(SketchCanvas *canvas, const QString &text, SketchKeyframe before,
                          SketchKeyframe after);
    void redo() override;
    void undo() override;

private:
    SketchKeyframe m_before, m_after;
};

} // namespace ms
