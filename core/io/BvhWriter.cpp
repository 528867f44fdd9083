#include "io/BvhWriter.h"

#include "io/WholeFile.h"
#include "motion/EulerAngles.h"

#include <QCoreApplication>

#include <charconv>
#include <vector>

namespace ms {

namespace {

void appendNumber(QByteArray &out, double value)
{
    // Shortest round-trip representation: exact and compact.
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value == 0.0 ? 0.0 : value);
    out.append(buffer, result.ptr - buffer);
}

void indent(QByteArray &out, int depth)
{
    out.append(QByteArray(depth, '\t'));
}

} // namespace

QByteArray BvhWriter::write(const Motion &motion)
{
    const Skeleton &skeleton = motion.skeleton();
    const int n = skeleton.jointCount();
    std::vector<bool> positions(n, false);
    for (int j = 0; j < n; ++j)
        positions[j] = !skeleton.joint(j).endSite &&
                       (skeleton.joint(j).parent < 0 || motion.hasAnimatedTranslation(j));
    // BVH has no rest rotations and no multiple roots: every rotation is written in full, and
    // the writer requires one root at index 0 (our readers and importers always produce that).
    QByteArray out;
    out.reserve(64 * n + motion.frameCount() * n * 30);
    out.append("HIERARCHY\n");
    const std::vector<std::vector<int>> children = [&] {
        std::vector<std::vector<int>> c(n);
        for (int j = 1; j < n; ++j)
            c[skeleton.joint(j).parent].push_back(j);
        return c;
    }();

    // Iterative depth-first walk so that a deep hierarchy cannot overflow the stack.
    struct Item
    {
        int joint;
        bool close;
    };
    std::vector<Item> stack{{0, false}};
    std::vector<int> channelOrder; // joints in the order their channels appear
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        const int j = item.joint;
        const int depth = skeleton.depth(j);
        if (item.close) {
            indent(out, depth);
            out.append("}\n");
            continue;
        }
        const Joint &joint = skeleton.joint(j);
        indent(out, depth);
        if (joint.endSite)
            out.append("End Site\n");
        else
            out.append(joint.parent < 0 ? "ROOT " : "JOINT ")
                .append(joint.name.toUtf8())
                .append('\n');
        indent(out, depth);
        out.append("{\n");
        indent(out, depth + 1);
        out.append("OFFSET");
        for (int k = 0; k < 3; ++k) {
            out.append(' ');
            appendNumber(out, joint.offset[k]);
        }
        out.append('\n');
        if (!joint.endSite) {
            indent(out, depth + 1);
            out.append(
                positions[j]
                    ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                    : "CHANNELS 3 Zrotation Xrotation Yrotation\n");
            channelOrder.push_back(j);
        }
        stack.push_back({j, true});
        for (auto it = children[j].rbegin(); it != children[j].rend(); ++it)
            stack.push_back({*it, false});
    }

    out.append("MOTION\nFrames: ").append(QByteArray::number(motion.frameCount()));
    out.append("\nFrame Time: ");
    appendNumber(out, 1.0 / motion.fps());
    out.append('\n');
    EulerOrder zxy;
    EulerOrder::parse(QStringLiteral("ZXY"), zxy);
    std::vector<Eigen::Vector3d> previous(n, Eigen::Vector3d::Zero());
    for (int f = 0; f < motion.frameCount(); ++f) {
        bool first = true;
        for (int j : channelOrder) {
            auto value = [&](double v) {
                if (!first)
                    out.append(' ');
                first = false;
                appendNumber(out, v);
            };
            if (positions[j])
                for (int k = 0; k < 3; ++k)
                    value(motion.translation(f, j)[k]);
            const Eigen::Vector3d angles = eulerDegreesFromQuaternion(
                zxy, motion.rotation(f, j), f > 0 ? &previous[j] : nullptr);
            previous[j] = angles;
            for (int k = 0; k < 3; ++k)
                value(angles[k]);
        }
        out.append('\n');
    }
    return out;
}

Status BvhWriter::writeFile(const Motion &motion, const QString &path)
{
    if (motion.jointCount() == 0 || motion.frameCount() == 0)
        return Status::failure(
            QCoreApplication::translate("BvhWriter", "nothing to write: the motion is empty"));
    for (int j = 1; j < motion.jointCount(); ++j)
        if (motion.skeleton().joint(j).parent < 0)
            return Status::failure(QCoreApplication::translate(
                "BvhWriter", "BVH holds one skeleton; this motion has several roots"));
    return writeWholeFile(path, write(motion));
}

} // namespace ms
