#include "TranslatedCommand.h"

#include <QHash>
#include <QUndoStack>

#include <utility>
#include <vector>

namespace ms {

namespace {

// The texts of a stack's macros: QUndoStack makes them plain QUndoCommands. Each is kept with
// the words it was last given, so that a macro the stack has since deleted, whose address a
// later one took, is not renamed.
class MacroTexts : public QObject
{
public:
    explicit MacroTexts(QUndoStack *stack) : QObject(stack) { setObjectName(name()); }

    // Found by name: without Q_OBJECT, findChild<MacroTexts *> would take any child.
    static MacroTexts *find(QUndoStack *stack)
    {
        return dynamic_cast<MacroTexts *>(
            stack->findChild<QObject *>(name(), Qt::FindDirectChildrenOnly));
    }
    static MacroTexts *of(QUndoStack *stack)
    {
        MacroTexts *texts = find(stack);
        return texts ? texts : new MacroTexts(stack);
    }
    static QString name() { return QStringLiteral("ms::MacroTexts"); }

    std::vector<TranslatedCommand::Text> open; // begun, not yet ended (macros nest)
    QHash<const QUndoCommand *, std::pair<QString, TranslatedCommand::Text>> made;
};

void sayAllAgain(QUndoCommand *command, MacroTexts *macros)
{
    if (auto *translated = dynamic_cast<TranslatedCommand *>(command)) {
        translated->sayAgain();
    } else if (macros) {
        const auto it = macros->made.find(command);
        if (it != macros->made.end() && it->first == command->text()) {
            it->first = it->second();
            command->setText(it->first);
        }
    }
    for (int i = 0; i < command->childCount(); ++i)
        sayAllAgain(const_cast<QUndoCommand *>(command->child(i)), macros);
}

} // namespace

TranslatedCommand::TranslatedCommand(Text text, QUndoCommand *parent) : QUndoCommand(parent)
{
    say(std::move(text));
}

void TranslatedCommand::say(Text text)
{
    m_text = std::move(text);
    setText(m_text());
}

void TranslatedCommand::sayAgain()
{
    setText(m_text());
}

void TranslatedCommand::retranslate(QUndoStack *stack)
{
    MacroTexts *macros = MacroTexts::find(stack);
    // The stack hands its steps out as const; their texts are theirs to change.
    for (int i = 0; i < stack->count(); ++i)
        sayAllAgain(const_cast<QUndoCommand *>(stack->command(i)), macros);
}

void TranslatedCommand::beginMacro(QUndoStack *stack, Text text)
{
    MacroTexts *macros = MacroTexts::of(stack);
    stack->beginMacro(text());
    macros->open.push_back(std::move(text));
}

void TranslatedCommand::endMacro(QUndoStack *stack)
{
    MacroTexts *macros = MacroTexts::of(stack);
    stack->endMacro();
    if (macros->open.empty())
        return;
    Text text = std::move(macros->open.back());
    macros->open.pop_back();
    // The outermost macro is now the step before the stack's index; a nested one is inside it.
    if (!macros->open.empty() || stack->index() < 1)
        return;
    const QUndoCommand *macro = stack->command(stack->index() - 1);
    if (macro && !dynamic_cast<const TranslatedCommand *>(macro))
        macros->made.insert(macro, {macro->text(), std::move(text)});
}

} // namespace ms
