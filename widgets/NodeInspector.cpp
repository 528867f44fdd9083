#include "NodeInspector.h"

#include "i18n/PhraseBreaks.h"

#include "GraphCommands.h"
#include "NodeItem.h"
#include "compose/DrawnPose.h"
#include "compose/RouteBend.h"
#include "graph/GraphEvaluator.h"

#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSpinBox>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace ms {

namespace {

constexpr int kLargestFrame = 10'000'000;

QString listText(const QList<int> &values)
{
    QStringList parts;
    for (const int v : values)
        parts << QString::number(v);
    return parts.join(u", "_qs);
}

// What a list of numbers from the sketch holds, in the words of what it is.
QString numbersText(const QString &name, const QList<double> &numbers)
{
    if (name == u"points") {
        const FloorRoute route = RouteBend::fromNumbers(numbers);
        return NodeInspector::tr("%n point(s), %1 m long, from the sketch's floor plan", "",
                                 int(route.size()))
            .arg(RouteBend::lengthOf(route), 0, 'f', 2);
    }
    if (name == u"at") {
        QStringList parts;
        for (const double at : numbers)
            parts << NodeInspector::tr("%1%").arg(std::lround(100 * at));
        return parts.isEmpty() ? NodeInspector::tr("none") : parts.join(u", "_qs);
    }
    return NodeInspector::tr("%n drawn pose(s), from the sketch", "",
                             int(numbers.size() / DrawnPose::kNumbers));
}

} // namespace

NodeInspector::NodeInspector(QWidget *parent)
    : QWidget(parent), m_title(new QLabel(this)), m_subtitle(new QLabel(this)),
      m_form(new QWidget(this)), m_layout(new QFormLayout(m_form)), m_problem(new QLabel(this)),
      m_placeholder(new QLabel(tr("Select a node to edit its parameters."), this))
{
    auto *layout = new QVBoxLayout(this);
    QFont title = m_title->font();
    title.setBold(true);
    title.setPointSizeF(title.pointSizeF() * 1.15);
    m_title->setFont(title);
    m_subtitle->setForegroundRole(QPalette::PlaceholderText);
    m_subtitle->setWordWrap(true);
    m_problem->setWordWrap(true);
    m_problem->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QPalette problem = m_problem->palette();
    problem.setColor(QPalette::WindowText, QColor(217, 54, 51));
    m_problem->setPalette(problem);
    m_placeholder->setAlignment(Qt::AlignCenter);
    m_placeholder->setWordWrap(true);
    m_placeholder->setForegroundRole(QPalette::PlaceholderText);
    m_layout->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_layout->setContentsMargins(0, 6, 0, 0);
    layout->addWidget(m_title);
    layout->addWidget(m_subtitle);
    layout->addWidget(m_form);
    layout->addWidget(m_problem);
    layout->addWidget(m_placeholder, 1);
    layout->addStretch();
    rebuild();
}

void NodeInspector::setGraph(MotionGraph *graph)
{
    m_graph = graph;
    m_node = -1;
    rebuild();
}

void NodeInspector::setUndoStack(QUndoStack *stack)
{
    if (m_stack)
        disconnect(m_stack, nullptr, this, nullptr);
    m_stack = stack;
    if (stack)
        connectGraphChanges(stack, this, [this](GraphChange) { refresh(); });
}

void NodeInspector::setEvaluator(GraphEvaluator *evaluator)
{
    if (m_evaluator)
        disconnect(m_evaluator, nullptr, this, nullptr);
    m_evaluator = evaluator;
    if (evaluator) {
        // Only what the node evaluates to: the fields are the user's while they type.
        connect(evaluator, &GraphEvaluator::evaluated, this, &NodeInspector::showEvaluation);
        connect(evaluator, &GraphEvaluator::busyChanged, this, &NodeInspector::showEvaluation);
    }
}

void NodeInspector::setNode(int id)
{
    m_node = m_graph && m_graph->node(id) ? id : -1;
    m_problem->clear();
    rebuild();
}

QWidget *NodeInspector::makeField(const ParameterSpec &spec)
{
    const QString name = spec.name;
    switch (spec.type) {
    case ParameterType::Int: {
        auto *box = new QSpinBox(m_form);
        box->setRange(int(spec.minimum), int(std::min<double>(spec.maximum, kLargestFrame)));
        if (spec.minimum < 0)
            box->setSpecialValueText(name == u"head" ? tr("as captured") : tr("last frame"));
        box->setKeyboardTracking(false);
        connect(box, &QSpinBox::valueChanged, this,
                [this, name](int value) { edit(name, value, true); });
        return box;
    }
    case ParameterType::Double: {
        if (spec.maximum == 1) {
            // A share, as animators set one: in percent.
            auto *box = new QSpinBox(m_form);
            box->setRange(int(spec.minimum * 100), 100);
            box->setSuffix(tr("%"));
            box->setSingleStep(10);
            box->setProperty("percent", true);
            box->setKeyboardTracking(false);
            connect(box, &QSpinBox::valueChanged, this,
                    [this, name](int value) { edit(name, value / 100.0, true); });
            return box;
        }
        auto *box = new QDoubleSpinBox(m_form);
        box->setRange(spec.minimum, 1000);
        box->setDecimals(3);
        box->setSingleStep(0.1);
        box->setKeyboardTracking(false);
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [this, name](double value) { edit(name, value, true); });
        return box;
    }
    case ParameterType::String: {
        auto *row = new QWidget(m_form);
        auto *layout = new QHBoxLayout(row);
        layout->setContentsMargins(0, 0, 0, 0);
        auto *line = new QLineEdit(row);
        line->setObjectName(name);
        line->setPlaceholderText(tr("a motion file or database clip"));
        connect(line, &QLineEdit::editingFinished, this, [this, name, line] {
            const GraphNode *n = m_graph ? m_graph->node(m_node) : nullptr;
            if (n && n->stringParameter(name) != line->text())
                edit(name, line->text(), false);
        });
        auto *button = new QToolButton(row);
        button->setText(tr("\u2026"));
        button->setToolTip(tr("Choose a motion file"));
        connect(button, &QToolButton::clicked, this, [this, name] { browse(name); });
        layout->addWidget(line, 1);
        layout->addWidget(button);
        return row;
    }
    case ParameterType::IntList: {
        auto *line = new QLineEdit(m_form);
        line->setPlaceholderText(name == u"blends" ? tr("frames per junction, e.g. 10, 12")
                                                   : tr("whole numbers, e.g. 0, 3"));
        connect(line, &QLineEdit::editingFinished, this, [this, name, line] {
            QList<int> values;
            const QStringList parts =
                line->text().split(QRegularExpression(u"[,;\\s]+"_qs), Qt::SkipEmptyParts);
            for (const QString &part : parts) {
                bool ok = false;
                values << part.toInt(&ok);
                if (!ok) {
                    m_problem->setText(
                        PhraseBreaks::wrapped(tr("\"%1\" is not a whole number").arg(part)));
                    return;
                }
            }
            const GraphNode *n = m_graph ? m_graph->node(m_node) : nullptr;
            if (n && values != n->intListParameter(name))
                edit(name, QVariant::fromValue(values), false);
        });
        return line;
    }
    case ParameterType::DoubleList:
        // What the sketch gave (a Warp's drawn poses, a route): shown, changed by drawing again.
        return new QLabel(m_form);
    }
    return nullptr;
}

void NodeInspector::changeEvent(QEvent *event)
{
    // The form's labels and texts are made with the node: make them again.
    if (event->type() == QEvent::LanguageChange) {
        m_placeholder->setText(PhraseBreaks::wrapped(tr("Select a node to edit its parameters.")));
        rebuild();
    }
    QWidget::changeEvent(event);
}

void NodeInspector::rebuild()
{
    while (m_layout->rowCount() > 0)
        m_layout->removeRow(0);
    m_fields.clear();
    const GraphNode *n = m_graph ? m_graph->node(m_node) : nullptr;
    m_placeholder->setVisible(!n);
    m_title->setVisible(n);
    m_subtitle->setVisible(n);
    m_form->setVisible(n);
    if (!n)
        return;
    m_kind = n->kind;
    m_title->setText(tr("%1 node #%2").arg(nodeKindTitle(n->kind)).arg(n->id));
    const QColor color = nodeKindColor(n->kind);
    m_title->setStyleSheet(u"border-left: 4px solid %1; padding-left: 6px;"_qs.arg(color.name()));
    for (const ParameterSpec &spec : parameterSpecs(n->kind)) {
        QWidget *field = makeField(spec);
        m_fields.insert(spec.name, field);
        m_layout->addRow(parameterTitle(n->kind, spec.name), field);
    }
    if (parameterSpecs(n->kind).empty())
        m_layout->addRow(new QLabel(tr("This node has no parameters."), m_form));
    refresh();
}

void NodeInspector::refresh()
{
    const GraphNode *n = m_graph ? m_graph->node(m_node) : nullptr;
    if (!n || n->kind != m_kind) {
        if (m_node >= 0 || !m_fields.isEmpty())
            setNode(n ? m_node : -1);
        return;
    }
    for (auto it = m_fields.begin(); it != m_fields.end(); ++it) {
        const QSignalBlocker blocker(*it);
        const QVariant value = n->parameters.value(it.key());
        if (auto *box = qobject_cast<QSpinBox *>(*it))
            box->setValue(box->property("percent").toBool()
                              ? int(std::lround(value.toDouble() * 100))
                              : value.toInt());
        else if (auto *label = qobject_cast<QLabel *>(*it))
            label->setText(numbersText(it.key(), value.value<QList<double>>()));
        else if (auto *real = qobject_cast<QDoubleSpinBox *>(*it))
            real->setValue(value.toDouble());
        else if (auto *line = qobject_cast<QLineEdit *>(*it))
            line->setText(listText(value.value<QList<int>>()));
        else if (auto *path = (*it)->findChild<QLineEdit *>(it.key()))
            path->setText(value.toString());
    }
    showEvaluation();
}

void NodeInspector::showEvaluation()
{
    const GraphNode *n = m_graph ? m_graph->node(m_node) : nullptr;
    if (!n || n->kind != m_kind)
        return;
    const GraphEvaluation result = m_graph->lastEvaluation(m_node);
    if (m_graph->outdatedNodes().contains(m_node)) {
        m_subtitle->setText(PhraseBreaks::wrapped(m_evaluator && m_evaluator->isBusy()
                                                      ? tr("Being evaluated\u2026")
                                                      : tr("Not evaluated")));
    } else if (result.ok()) {
        const Motion &motion = result.result->motion;
        m_subtitle->setText(PhraseBreaks::wrapped(
            tr("Makes %1 frames (%2 s at %3 fps)")
                .arg(motion.frameCount())
                .arg(motion.frameCount() / std::max(1.0, motion.fps()), 0, 'f', 2)
                .arg(motion.fps())));
        if (!PhraseBreaks::plain(m_problem->text()).startsWith(tr("Refused: ")))
            m_problem->clear();
    } else {
        m_subtitle->setText(PhraseBreaks::wrapped(
            result.errorNode == m_node ? tr("Does not evaluate")
                                       : tr("Waits on node %1").arg(result.errorNode)));
        m_problem->setText(PhraseBreaks::wrapped(result.error));
    }
}

void NodeInspector::edit(const QString &name, const QVariant &value, bool mergeable)
{
    if (!m_graph || !m_stack || !m_graph->node(m_node))
        return;
    m_problem->clear();
    if (Status status = pushGraphCommand(m_stack, std::make_unique<SetParameterCommand>(
                                                      m_graph, m_node, name, value, mergeable));
        !status) {
        m_problem->setText(PhraseBreaks::wrapped(tr("Refused: %1").arg(status.error())));
        emit statusMessage(status.error());
        refresh();
    }
}

void NodeInspector::browse(const QString &name)
{
    const GraphNode *n = m_graph ? m_graph->node(m_node) : nullptr;
    if (!n)
        return;
    const QDir base(m_baseFolder.isEmpty() ? QDir::homePath() : m_baseFolder);
    const QString current = n->stringParameter(name);
    const QString chosen = QFileDialog::getOpenFileName(
        this, tr("Choose a Motion Clip"),
        current.isEmpty() ? base.path() : base.absoluteFilePath(current),
        tr("Motion files (*.bvh *.amc *.fbx *.glb *.gltf *.dae);;All files (*)"));
    if (chosen.isEmpty())
        return;
    const QString relative = base.relativeFilePath(chosen);
    edit(name, !m_baseFolder.isEmpty() && !relative.startsWith(u"../"_qs) ? relative : chosen,
         false);
}

} // namespace ms
