#include "cli/DeliveryOptions.h"

#include "cli/Cli.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <cmath>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(Cli)
};

} // namespace

QString takeDeliveryOptions(QStringList &args, DeliveryOptions &options)
{
    QString fps, frames, units, up, root, rigFrame;
    for (const char *name :
         {"--rig", "--rig-frame", "--fps", "--frames", "--units", "--up", "--root"}) {
        QString value;
        if (!Cli::takeOption(args, QString::fromLatin1(name), value))
            return Tr::tr("%1 needs a value").arg(QString::fromLatin1(name));
        QString *into = name == std::string_view("--rig")         ? &options.rig
                        : name == std::string_view("--rig-frame") ? &rigFrame
                        : name == std::string_view("--fps")       ? &fps
                        : name == std::string_view("--frames")    ? &frames
                        : name == std::string_view("--units")     ? &units
                        : name == std::string_view("--up")        ? &up
                                                                  : &root;
        if (!value.isEmpty())
            *into = value;
    }
    const bool rootBone = args.removeAll(u"--root-bone"_qs) > 0;

    ExportOptions &o = options.file;
    bool ok = true;
    if (!rigFrame.isEmpty() && ((options.rigFrame = rigFrame.toInt(&ok)) < 0 || !ok))
        return Tr::tr("--rig-frame takes a frame of the rig file, from 0 (got \"%1\")")
            .arg(rigFrame);
    if (!fps.isEmpty() &&
        (!std::isfinite(o.fps = fps.toDouble(&ok)) || !ok || o.fps < ExportOptions::kSlowestFps ||
         o.fps > ExportOptions::kFastestFps))
        return Tr::tr("--fps takes a frame rate from 1 to 1000 (got \"%1\")").arg(fps);
    if (!frames.isEmpty()) {
        // "A-B", "A-" (to the end), in the motion's own frame numbers.
        const QStringList ends = frames.split(u'-');
        bool okFirst = true, okLast = true;
        if (ends.size() != 2 || ends[0].isEmpty())
            okFirst = false;
        else
            o.firstFrame = ends[0].toInt(&okFirst);
        o.lastFrame = ends.size() == 2 && !ends[1].isEmpty() ? ends[1].toInt(&okLast) : -1;
        if (!okFirst || !okLast || o.firstFrame < 0 ||
            (o.lastFrame >= 0 && o.lastFrame < o.firstFrame))
            return Tr::tr("--frames takes a range FIRST-LAST or FIRST- (got \"%1\")").arg(frames);
    }
    if (!units.isEmpty()) {
        const auto parsed = ExportOptions::unitsFromName(units);
        if (!parsed)
            return Tr::tr("--units takes cm, m or as-is (got \"%1\")").arg(units);
        o.units = *parsed;
    }
    if (!up.isEmpty()) {
        const auto parsed = ExportOptions::upFromName(up);
        if (!parsed)
            return Tr::tr("--up takes y or z (got \"%1\")").arg(up);
        o.up = *parsed;
    }
    if (!root.isEmpty()) {
        const auto parsed = ExportOptions::rootFromName(root);
        if (!parsed)
            return Tr::tr("--root takes keep, origin or in-place (got \"%1\")").arg(root);
        o.root = *parsed;
        // A root option given says all there is of the root: a project's root bone goes.
        o.rootBone = false;
    }
    if (rootBone)
        o.rootBone = true;
    if (o.rootBone && o.root != RootMotion::InPlace)
        return Tr::tr("--root-bone goes with --root in-place");
    return {};
}

Result<std::shared_ptr<const Character>> deliveryCharacter(const DeliveryOptions &options)
{
    using R = Result<std::shared_ptr<const Character>>;
    if (options.rig.isEmpty())
        return std::shared_ptr<const Character>();
    Result<Character> character = Character::load(options.rig, options.rigFrame);
    if (!character)
        return R::failure(Tr::tr("--rig %1: %2").arg(options.rig, character.error()));
    return std::make_shared<const Character>(std::move(*character));
}

QString ignoredOptions(const DeliveryOptions &options, const QString &outPath)
{
    const QString suffix = QFileInfo(outPath).suffix().toLower();
    if (!ExportOptions::unitsApplyTo(suffix) && options.file.units != ExportOptions::Units::AsIs)
        return Tr::tr("warning: --units has no effect on glTF, which is always in metres");
    if (!ExportOptions::upAxisAppliesTo(suffix) && options.file.up != ExportOptions::UpAxis::Y)
        return Tr::tr("warning: --up z has no effect on %1 (only FBX declares its up axis)")
            .arg(suffix.toUpper());
    return {};
}

QString deliveryUsage()
{
    return Tr::tr("  --rig CHARACTER        put the motion on this rig (FBX, glTF, BVH, DAE)\n"
                  "  --rig-frame N          the rig's frame that is its reference pose (else\n"
                  "                         its first frame or rest pose: the T- or A-pose)\n"
                  "  --fps N                resample to this frame rate\n"
                  "  --frames FIRST-LAST    write these frames only\n"
                  "  --units cm|m|as-is     length unit (BVH, FBX; glTF is in metres)\n"
                  "  --up y|z               up axis (FBX)\n"
                  "  --root keep|origin|in-place\n"
                  "                         the root as captured, starting at the origin, or\n"
                  "                         in place\n"
                  "  --root-bone            with --root in-place: keep the travel on a root\n"
                  "                         joint\n");
}

} // namespace ms
