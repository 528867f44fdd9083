#include "graph/GraphNode.h"

#include "sketch/SketchFile.h"

#include <QCoreApplication>

#include <cmath>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(MotionGraph)
};

struct KindInfo
{
    NodeKind kind;
    const char16_t *name;
};
constexpr KindInfo kKinds[] = {
    {NodeKind::Clip, u"clip"},     {NodeKind::Cut, u"cut"},
    {NodeKind::Blend, u"blend"},   {NodeKind::Concatenate, u"concatenate"},
    {NodeKind::Mirror, u"mirror"}, {NodeKind::Speed, u"speed"},
    {NodeKind::Warp, u"warp"},     {NodeKind::Route, u"route"},
    {NodeKind::Output, u"output"},
};

// A finite number given as a number (text that reads as one is not).
std::optional<double> realNumber(const QVariant &value)
{
    bool ok = false;
    const double d = value.toDouble(&ok);
    if (!ok || value.typeId() == QMetaType::QString || !std::isfinite(d))
        return std::nullopt;
    return d;
}

std::optional<int> wholeNumber(const QVariant &value)
{
    const std::optional<double> d = realNumber(value);
    if (!d || *d != std::floor(*d) || std::abs(*d) > 1e9)
        return std::nullopt;
    return int(*d);
}

// The items of a list given as QList<T> (as the graph keeps it) or as a QVariantList (as JSON
// and scripts give it); none when the value is no list.
template <typename T> std::optional<QVariantList> listItems(const QVariant &value)
{
    if (value.typeId() == QMetaType::QVariantList)
        return value.toList();
    if (value.typeId() != qMetaTypeId<QList<T>>())
        return std::nullopt;
    QVariantList items;
    for (const T &item : value.value<QList<T>>())
        items << item;
    return items;
}

} // namespace

int GraphNode::inputCount() const
{
    switch (kind) {
    case NodeKind::Clip:
        return 0;
    case NodeKind::Blend:
        return 2;
    case NodeKind::Concatenate:
        return intParameter(u"inputs"_qs);
    default:
        return 1;
    }
}

QString GraphNode::inputName(int port) const
{
    if (kind == NodeKind::Blend)
        return port == 0 ? Tr::tr("from") : Tr::tr("into");
    if (kind == NodeKind::Concatenate)
        return Tr::tr("clip %1").arg(port + 1);
    return Tr::tr("motion");
}

QString GraphNode::describe() const
{
    return Tr::tr("node %1 (%2)").arg(id).arg(nodeKindName(kind));
}

QString nodeKindName(NodeKind kind)
{
    for (const KindInfo &k : kKinds)
        if (k.kind == kind)
            return QString::fromUtf16(k.name);
    return {};
}

std::optional<NodeKind> nodeKindFromName(const QString &name)
{
    for (const KindInfo &k : kKinds)
        if (name == QString::fromUtf16(k.name))
            return k.kind;
    return std::nullopt;
}

std::vector<NodeKind> allNodeKinds()
{
    std::vector<NodeKind> kinds;
    for (const KindInfo &k : kKinds)
        kinds.push_back(k.kind);
    return kinds;
}

const std::vector<ParameterSpec> &parameterSpecs(NodeKind kind)
{
    constexpr double kNoBound = -std::numeric_limits<double>::infinity();
    using T = ParameterType;
    // label: what the clip is (the database's label), shown on its card; nothing reads it.
    static const std::vector<ParameterSpec> clip = {{u"path"_qs, T::String, QString(), 0},
                                                    {u"take"_qs, T::Int, 0, 0},
                                                    {u"in"_qs, T::Int, 0, 0},
                                                    {u"out"_qs, T::Int, -1, -1},
                                                    {u"label"_qs, T::String, QString(), 0}};
    static const std::vector<ParameterSpec> cutSpecs = {{u"first"_qs, T::Int, 0, 0},
                                                        {u"last"_qs, T::Int, -1, -1}};
    static const std::vector<ParameterSpec> blend = {{u"frames"_qs, T::Int, 10, 0}};
    static const std::vector<ParameterSpec> concatenate = {
        {u"inputs"_qs, T::Int, 2, 1},
        {u"blends"_qs, T::IntList, QVariant::fromValue(QList{10}), 0}};
    static const std::vector<ParameterSpec> speed = {{u"factor"_qs, T::Double, 1.0, 0}};
    static const std::vector<ParameterSpec> warp = {
        {u"keys"_qs, T::IntList, QVariant::fromValue(QList<int>()), 0},
        {u"times"_qs, T::IntList, QVariant::fromValue(QList<int>()), 0},
        {u"timing"_qs, T::Int, 1, 0},
        {u"head"_qs, T::Int, -1, -1},
        {u"follow"_qs, T::Double, 0.0, 0, 1},
        {u"drawings"_qs, T::DoubleList, QVariant::fromValue(QList<double>()), kNoBound},
        {u"keyframes"_qs, T::IntList, QVariant::fromValue(QList<int>()), 0}};
    static const std::vector<ParameterSpec> route = {
        {u"points"_qs, T::DoubleList, QVariant::fromValue(QList<double>()),
         -SketchFile::kFarthestPathPoint, SketchFile::kFarthestPathPoint},
        {u"keyframes"_qs, T::IntList, QVariant::fromValue(QList<int>()), 0},
        {u"at"_qs, T::DoubleList, QVariant::fromValue(QList<double>()), 0, 1},
        {u"walk"_qs, T::Int, 1, 0, 1}};
    static const std::vector<ParameterSpec> none;
    switch (kind) {
    case NodeKind::Clip:
        return clip;
    case NodeKind::Cut:
        return cutSpecs;
    case NodeKind::Blend:
        return blend;
    case NodeKind::Concatenate:
        return concatenate;
    case NodeKind::Speed:
        return speed;
    case NodeKind::Warp:
        return warp;
    case NodeKind::Route:
        return route;
    default:
        return none;
    }
}

const ParameterSpec *parameterSpec(NodeKind kind, const QString &name)
{
    for (const ParameterSpec &spec : parameterSpecs(kind))
        if (spec.name == name)
            return &spec;
    return nullptr;
}

std::optional<QVariant> normalizedParameter(NodeKind kind, const QString &name,
                                            const QVariant &value, QString *why)
{
    const ParameterSpec *spec = parameterSpec(kind, name);
    auto refuse = [&](const QString &reason) -> std::optional<QVariant> {
        if (why)
            *why = reason;
        return std::nullopt;
    };
    if (!spec)
        return refuse(Tr::tr("a %1 node has no parameter \"%2\"").arg(nodeKindName(kind), name));
    auto message = [&](const char *text) { return Tr::tr(text).arg(name); };
    const QString tooSmall = Tr::tr("\"%1\" must be at least %2").arg(name).arg(spec->minimum);
    switch (spec->type) {
    case ParameterType::String:
        if (value.typeId() != QMetaType::QString)
            return refuse(message("\"%1\" must be text"));
        return value;
    case ParameterType::Int: {
        const std::optional<int> n = wholeNumber(value);
        if (!n)
            return refuse(message("\"%1\" must be a whole number"));
        if (*n < spec->minimum)
            return refuse(tooSmall);
        if (*n > spec->maximum)
            return refuse(Tr::tr("\"%1\" must be at most %2").arg(name).arg(spec->maximum));
        return QVariant(*n);
    }
    case ParameterType::Double: {
        const std::optional<double> d = realNumber(value);
        if (!d)
            return refuse(message("\"%1\" must be a number"));
        if (*d < spec->minimum)
            return refuse(tooSmall);
        if (*d > spec->maximum)
            return refuse(Tr::tr("\"%1\" must be at most %2").arg(name).arg(spec->maximum));
        return QVariant(*d);
    }
    case ParameterType::DoubleList: {
        const std::optional<QVariantList> items = listItems<double>(value);
        if (!items)
            return refuse(message("\"%1\" must be a list of numbers"));
        QList<double> list;
        for (const QVariant &item : *items) {
            const std::optional<double> d = realNumber(item);
            if (!d)
                return refuse(message("\"%1\" must be a list of numbers"));
            if (*d < spec->minimum)
                return refuse(tooSmall);
            if (*d > spec->maximum)
                return refuse(Tr::tr("\"%1\" must be at most %2").arg(name).arg(spec->maximum));
            list << *d;
        }
        return QVariant::fromValue(list);
    }
    case ParameterType::IntList: {
        const std::optional<QVariantList> items = listItems<int>(value);
        if (!items)
            return refuse(message("\"%1\" must be a list of whole numbers"));
        QList<int> list;
        for (const QVariant &item : *items) {
            const std::optional<int> n = wholeNumber(item);
            if (!n)
                return refuse(message("\"%1\" must be a list of whole numbers"));
            if (*n < spec->minimum)
                return refuse(tooSmall);
            list << *n;
        }
        return QVariant::fromValue(list);
    }
    }
    return std::nullopt;
}

GraphNode defaultNode(NodeKind kind)
{
    GraphNode node;
    node.kind = kind;
    for (const ParameterSpec &spec : parameterSpecs(kind))
        node.parameters.insert(spec.name, spec.defaultValue);
    return node;
}

} // namespace ms
