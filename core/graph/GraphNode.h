#pragma once

#include <QList>
#include <QPointF>
#include <QString>
#include <QVariant>
#include <QVariantMap>

#include <limits>
#include <optional>
#include <vector>

namespace ms {

enum class NodeKind { Clip, Cut, Blend, Concatenate, Mirror, Speed, Warp, Route, Output };

// What travels along an edge. Only motions do for now; ports carry a type so that parameter
// inputs (a blend length driven by another node) can come without changing the graph's rules.
enum class PortType { Motion };

enum class ParameterType { Int, Double, String, IntList, DoubleList };

// A parameter a node kind has: the editor's inspector and the project file go by these.
struct ParameterSpec
{
    QString name;
    ParameterType type = ParameterType::Int;
    QVariant defaultValue;
    double minimum = 0; // for numbers, and for every element of an IntList
    double maximum = std::numeric_limits<double>::infinity();
};

// One node of a MotionGraph. Parameters are kept as QVariants of the spec's type (int, double,
// QString, QList<int>), so that an inspector and a file reader can treat every kind alike.
struct GraphNode
{
    int id = 0;
    NodeKind kind = NodeKind::Output;
    QPointF position; // where the node editor shows it
    QVariantMap parameters;

    int inputCount() const;
    int outputCount() const { return kind == NodeKind::Output ? 0 : 1; }
    PortType inputType(int) const { return PortType::Motion; }
    PortType outputType(int) const { return PortType::Motion; }
    QString inputName(int port) const;

    int intParameter(const QString &name) const { return parameters.value(name).toInt(); }
    double doubleParameter(const QString &name) const { return parameters.value(name).toDouble(); }
    QString stringParameter(const QString &name) const { return parameters.value(name).toString(); }
    QList<int> intListParameter(const QString &name) const
    {
        return parameters.value(name).value<QList<int>>();
    }
    QList<double> doubleListParameter(const QString &name) const
    {
        return parameters.value(name).value<QList<double>>();
    }
    // "node 3 (blend)", how messages name it.
    QString describe() const;
};

// The names kinds have in files ("clip", "concatenate", ...).
QString nodeKindName(NodeKind kind);
std::optional<NodeKind> nodeKindFromName(const QString &name);
std::vector<NodeKind> allNodeKinds();

// Clip: path (a file, or a database motion's path relative to the database folder), take, in,
// out (-1: the last frame). Cut: first, last (-1: the last frame). Blend: frames. Concatenate:
// inputs, blends (one per junction). Speed: factor. Warp: keys (frames of the source clip where
// the sketched keyframes' poses are), times (the output frames they play at, counted from the
// first key's), timing (1: play them then, 0: as captured), head (the output frames before the
// first key, its frames stretched to fill them; -1: as captured), follow (0..1: how far the
// poses at the keys are bent towards the drawings) and drawings (DrawnPose::kNumbers numbers
// per key, as the sketch drew it) and keyframes (the sketch keyframe, from 0, each key shows:
// a new drawing of it is followed at once). Route: points (the route on the floor, x0, z0, x1,
// z1, ... in metres), keyframes (sketch keyframes, from 0, pinned to points of it) and at (for
// each, where along the route, 0..1 of its length) and walk (1: a motion that would stop short
// of the route's end walks on along its own cycle, 0: it goes as far as it goes).
// Mirror and Output have none.
const std::vector<ParameterSpec> &parameterSpecs(NodeKind kind);
const ParameterSpec *parameterSpec(NodeKind kind, const QString &name);

// The value in the parameter's own type, or the reason it cannot be one (a whole number given
// as 2.5, a negative frame count, a parameter the kind does not have).
std::optional<QVariant> normalizedParameter(NodeKind kind, const QString &name,
                                            const QVariant &value, QString *why);

// A node of a kind with every parameter at its default.
GraphNode defaultNode(NodeKind kind);

} // namespace ms
