#include "io/ExportOptions.h"

#include "compose/MotionCut.h"
#include "motion/Resample.h"
#include "motion/Units.h"

#include <QCoreApplication>

#include <cmath>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(ExportOptions)
};

QString unitsName(ExportOptions::Units units)
{
    switch (units) {
    case ExportOptions::Units::Centimeters:
        return u"cm"_qs;
    case ExportOptions::Units::Meters:
        return u"m"_qs;
    case ExportOptions::Units::AsIs:
        break;
    }
    return u"as-is"_qs;
}

} // namespace

QString ExportOptions::rootName(RootMotion root)
{
    switch (root) {
    case RootMotion::Origin:
        return u"origin"_qs;
    case RootMotion::InPlace:
        return u"in-place"_qs;
    case RootMotion::Keep:
        break;
    }
    return u"keep"_qs;
}

std::optional<RootMotion> ExportOptions::rootFromName(const QString &name)
{
    for (RootMotion r : {RootMotion::Keep, RootMotion::Origin, RootMotion::InPlace})
        if (name == rootName(r))
            return r;
    return std::nullopt;
}

std::optional<ExportOptions::Units> ExportOptions::unitsFromName(const QString &name)
{
    for (Units u : {Units::AsIs, Units::Centimeters, Units::Meters})
        if (name == unitsName(u))
            return u;
    return std::nullopt;
}

std::optional<ExportOptions::UpAxis> ExportOptions::upFromName(const QString &name)
{
    if (name.compare(u"y"_qs, Qt::CaseInsensitive) == 0)
        return UpAxis::Y;
    if (name.compare(u"z"_qs, Qt::CaseInsensitive) == 0)
        return UpAxis::Z;
    return std::nullopt;
}

QJsonObject ExportOptions::toJson() const
{
    QJsonObject json{{u"units"_qs, unitsName(units)},
                     {u"up"_qs, up == UpAxis::Z ? u"z"_qs : u"y"_qs},
                     {u"root"_qs, rootName(root)},
                     {u"root_bone"_qs, rootBone}};
    if (fps > 0)
        json[u"fps"_qs] = fps;
    if (firstFrame > 0)
        json[u"first_frame"_qs] = firstFrame;
    if (lastFrame >= 0)
        json[u"last_frame"_qs] = lastFrame;
    return json;
}

Result<ExportOptions> ExportOptions::fromJson(const QJsonObject &json)
{
    using R = Result<ExportOptions>;
    ExportOptions o;
    o.fps = json[u"fps"_qs].toDouble(0);
    if (!(o.fps == 0 || (o.fps >= kSlowestFps && o.fps <= kFastestFps)))
        return R::failure(Tr::tr("export options: fps %1 is not a frame rate").arg(o.fps));
    o.firstFrame = json[u"first_frame"_qs].toInt(0);
    o.lastFrame = json[u"last_frame"_qs].toInt(-1);
    if (o.firstFrame < 0 || (o.lastFrame >= 0 && o.lastFrame < o.firstFrame))
        return R::failure(
            Tr::tr("export options: frames %1-%2 are no range").arg(o.firstFrame).arg(o.lastFrame));
    const auto units = unitsFromName(json[u"units"_qs].toString(u"as-is"_qs));
    const auto up = upFromName(json[u"up"_qs].toString(u"y"_qs));
    const auto root = rootFromName(json[u"root"_qs].toString(u"keep"_qs));
    if (!units || !up || !root)
        return R::failure(Tr::tr("export options: unknown units, up axis or root motion"));
    o.units = *units;
    o.up = *up;
    o.root = *root;
    o.rootBone = json[u"root_bone"_qs].toBool(false);
    return o;
}

bool ExportOptions::unitsApplyTo(const QString &suffix)
{
    const QString s = suffix.toLower();
    return s != u"glb" && s != u"gltf";
}

bool ExportOptions::upAxisAppliesTo(const QString &suffix)
{
    return suffix.toLower() == u"fbx";
}

Result<PreparedMotion> preparedForExport(const Motion &motion, const ExportOptions &options,
                                         const QString &suffix)
{
    using R = Result<PreparedMotion>;
    if (motion.frameCount() == 0)
        return R::failure(Tr::tr("the motion has no frames to write"));
    if (options.fps != 0 &&
        !(options.fps >= ExportOptions::kSlowestFps && options.fps <= ExportOptions::kFastestFps))
        return R::failure(Tr::tr("a frame rate of %1 is outside %2 to %3 fps")
                              .arg(options.fps)
                              .arg(ExportOptions::kSlowestFps)
                              .arg(ExportOptions::kFastestFps));
    Motion out = motion;
    const int last = options.lastFrame < 0 ? motion.frameCount() - 1 : options.lastFrame;
    if (options.firstFrame > 0 || last < motion.frameCount() - 1) {
        if (last >= motion.frameCount() || options.firstFrame > last)
            return R::failure(Tr::tr("frames %1-%2 are outside the motion's 0-%3")
                                  .arg(options.firstFrame)
                                  .arg(last)
                                  .arg(motion.frameCount() - 1));
        Result<Motion> range = cut(motion, options.firstFrame, last);
        if (!range)
            return R::failure(range.error());
        out = std::move(*range);
    }
    // The unit is told from the motion as it is (a root added for root motion would change
    // what its humanoid map sees).
    const LengthUnit unit = lengthUnitOf(out);
    out = withRootMotion(out, options.root, options.rootBone);
    if (options.fps > 0 && std::abs(options.fps - out.fps()) > 1e-9 * options.fps)
        out = resampled(out, options.fps);

    double meters = unit.meters; // of one unit of what is written
    if (!ExportOptions::unitsApplyTo(suffix) || options.units == ExportOptions::Units::Meters)
        meters = 1.0;
    else if (options.units == ExportOptions::Units::Centimeters)
        meters = 0.01;
    if (std::abs(meters - unit.meters) > 1e-12 * meters)
        out = scaled(out, unit.meters / meters);
    out.skeleton().setMetersPerUnit(meters);
    return PreparedMotion{std::move(out), meters * 100.0};
}

} // namespace ms
