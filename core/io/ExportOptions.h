#pragma once

#include "Result.h"
#include "compose/RootMotion.h"
#include "motion/Motion.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace ms {

// How a motion is delivered into an animator's scene: one set for the window's export dialog,
// the CLI and a project, so that each writes the same file from the same choices.
struct ExportOptions
{
    enum class Units { AsIs, Centimeters, Meters };
    enum class UpAxis { Y, Z };

    double fps = 0; // resampled to this rate (kSlowestFps to kFastestFps); 0 keeps the motion's
    // What a file may be resampled to: slower than a frame a second is no motion any reader
    // here takes back, and faster than 1,000 only a size bomb.
    static constexpr double kSlowestFps = 1;
    static constexpr double kFastestFps = 1000;
    int firstFrame = 0;        // the range written, in the motion's frames, inclusive
    int lastFrame = -1;        // -1: to the last frame
    Units units = Units::AsIs; // BVH and FBX; glTF is always in metres
    UpAxis up = UpAxis::Y;     // FBX
    RootMotion root = RootMotion::Keep;
    bool rootBone = false; // with RootMotion::InPlace, the travel kept on a root joint

    bool operator==(const ExportOptions &) const = default;

    QJsonObject toJson() const;
    // Missing keys keep their defaults; a value that is not one of the choices is an error.
    static Result<ExportOptions> fromJson(const QJsonObject &json);

    // The words the CLI and the files use: "keep", "origin", "in-place"; "cm", "m"; "y", "z".
    static QString rootName(RootMotion root);
    static std::optional<RootMotion> rootFromName(const QString &name);
    static std::optional<Units> unitsFromName(const QString &name);
    static std::optional<UpAxis> upFromName(const QString &name);

    // Which formats (by file suffix, any case) take which options: glTF's unit is the metre by
    // definition, and only FBX declares an up axis.
    static bool unitsApplyTo(const QString &suffix);
    static bool upAxisAppliesTo(const QString &suffix);
};

// The motion as it will be written to a file of this suffix: cut to the range, its root
// motion made what was asked, resampled, and in the unit the file will hold (glTF: metres).
// Returns also how many centimetres the result's unit is, which an FBX file declares.
struct PreparedMotion
{
    Motion motion;
    double centimetersPerUnit = 1.0;
};
Result<PreparedMotion> preparedForExport(const Motion &motion, const ExportOptions &options,
                                         const QString &suffix);

} // namespace ms
