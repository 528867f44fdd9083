#pragma once

#include "TranslatedCommand.h"
#include "sketch/Sketch.h"

#include <QCoreApplication>
#include <QPointer>
#include <QUndoCommand>

#include <optional>

class QUndoStack;

namespace ms {

class Storyboard;

// The undo steps of the storyboard: one per stroke drawn or erased, drawing cleared or
// replaced, joints placed, keyframe added, duplicated, removed or moved in time, and segment
// start. Each names its keyframe by key, so it acts on that keyframe wherever the keyframe now
// sits; the views follow the model's signals to the keyframe it changed. Only a move in time
// merges (spin-box steps on one keyframe). A command whose storyboard is gone does nothing.
class StoryboardCommand : public TranslatedCommand
{
    Q_DECLARE_TR_FUNCTIONS(StoryboardCommand)
public:
    // command on the stack, or done at once and dropped when there is no stack.
    static void apply(QUndoStack *stack, QUndoCommand *command);

protected:
    StoryboardCommand(Storyboard *storyboard, int key, Text text);
    Storyboard *storyboard() const { return m_storyboard; }
    int key() const { return m_key; }

private:
    QPointer<Storyboard> m_storyboard;
    int m_key;
};

class AddStrokeCommand : public StoryboardCommand
{
public:
    AddStrokeCommand(Storyboard *storyboard, int key, Stroke stroke);
    void redo() override;
    void undo() override;

private:
    Stroke m_stroke;
};

class EraseStrokeCommand : public StoryboardCommand
{
public:
    EraseStrokeCommand(Storyboard *storyboard, int key, int index);
    void redo() override;
    void undo() override;

private:
    int m_index;
    Stroke m_stroke;
};

// Strokes, placed joints and trails replaced together: the drawing cleared, or a clip's pose
// dropped on the keyframe.
class SetDrawingCommand : public StoryboardCommand
{
public:
    SetDrawingCommand(Storyboard *storyboard, int key, Text text, SketchKeyframe after);
    void redo() override;
    void undo() override;

private:
    SketchKeyframe m_before, m_after;
};

// Joints placed by hand, or back to the recognised ones (nullopt); with anyLimbs, the limbs
// left to the search too (a partial figure's missing limbs stay out once its joints are
// placed).
class SetJointsCommand : public StoryboardCommand
{
public:
    SetJointsCommand(Storyboard *storyboard, int key, Text text, std::optional<SketchJoints> after,
                     std::optional<AnyLimbs> anyLimbs = std::nullopt);
    void redo() override;
    void undo() override;

private:
    std::optional<SketchJoints> m_before, m_after;
    AnyLimbs m_anyBefore;
    std::optional<AnyLimbs> m_anyAfter;
};

// The limbs a keyframe leaves to the search ("any").
class SetAnyLimbsCommand : public StoryboardCommand
{
public:
    SetAnyLimbsCommand(Storyboard *storyboard, int key, Text text, AnyLimbs after);
    void redo() override;
    void undo() override;

private:
    AnyLimbs m_before, m_after;
};

// The keyframe's motion trails, one drawn, replaced or erased.
class SetTrailsCommand : public StoryboardCommand
{
public:
    SetTrailsCommand(Storyboard *storyboard, int key, Text text, std::vector<Trail> after);
    void redo() override;
    void undo() override;

private:
    std::vector<Trail> m_before, m_after;
};

// A keyframe added (or duplicated) at index, or removed from it, with its drawing, time, key and
// segment start as they were: every later step is undone before this one, so that is what the
// storyboard holds again when it is.
class KeyframeCommand : public StoryboardCommand
{
public:
    // Adds keyframe at index under a new key.
    KeyframeCommand(Storyboard *storyboard, int index, SketchKeyframe keyframe, Text text);
    // Removes the keyframe at index.
    KeyframeCommand(Storyboard *storyboard, int index, Text text);
    void redo() override { m_adds ? put() : take(); }
    void undo() override { m_adds ? take() : put(); }

private:
    void put();
    void take();

    bool m_adds;
    int m_index;
    SketchKeyframe m_keyframe;
    bool m_starts = false;
    std::vector<std::vector<int>> m_ownLayout; // before a removal, when a file's own
};

// A keyframe's move in time (which may change its place among the others).
class RetimeCommand : public StoryboardCommand
{
public:
    RetimeCommand(Storyboard *storyboard, int key, double to);
    void redo() override;
    void undo() override;
    int id() const override { return 0x7e71; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    double m_from, m_to;
};

// "New segment" ticked or cleared on a keyframe.
class SegmentStartCommand : public StoryboardCommand
{
public:
    SegmentStartCommand(Storyboard *storyboard, int key, bool starts);
    void redo() override;
    void undo() override;

private:
    bool m_starts;
};

// The route drawn on the floor plan, drawn anew (its pins kept where they are along it) or
// cleared with its pins.
class RouteCommand : public StoryboardCommand
{
public:
    RouteCommand(Storyboard *storyboard, std::vector<Eigen::Vector2d> after);
    void redo() override;
    void undo() override;

private:
    std::vector<Eigen::Vector2d> m_before, m_after;
    std::vector<std::pair<int, double>> m_pinsBefore;
};

// A keyframe pinned to a point of the route, moved along it, or unpinned (nullopt).
class PinCommand : public StoryboardCommand
{
public:
    PinCommand(Storyboard *storyboard, int key, std::optional<double> at);
    void redo() override;
    void undo() override;

private:
    std::optional<double> m_before, m_after;
};

} // namespace ms
