#pragma once

#include <QUndoCommand>

#include <functional>

class QUndoStack;

namespace ms {

// An undo step whose text follows the language: it keeps how to say what it does, not the
// words once said, and says it again when the language changes. A history's older entries
// would otherwise stay in the language they were made in, and a step made after a switch mix
// the two (a translated verb about a parameter named in English).
class TranslatedCommand : public QUndoCommand
{
public:
    using Text = std::function<QString()>;

    explicit TranslatedCommand(Text text, QUndoCommand *parent = nullptr);
    // Says the step as `text` from now on.
    void say(Text text);
    // Says it again in the language now.
    void sayAgain();

    // Says every step of `stack` again in the language now: its TranslatedCommands, and the
    // macros begun with beginMacro() below. Call it on QEvent::LanguageChange, before the
    // undo and redo actions are made again.
    static void retranslate(QUndoStack *stack);
    // QUndoStack::beginMacro and endMacro, the macro's text said again after a switch.
    static void beginMacro(QUndoStack *stack, Text text);
    static void endMacro(QUndoStack *stack);

private:
    Text m_text;
};

} // namespace ms
