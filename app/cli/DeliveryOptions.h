#pragma once

#include "compose/Character.h"
#include "io/ExportOptions.h"

#include <QString>
#include <QStringList>

#include <memory>

namespace ms {

// What convert, compose and export share: the character the motion is put on and how the
// file is written (DESIGN.md, "Delivering the motion").
struct DeliveryOptions
{
    QString rig;       // a character's rig file; empty: the motion's own skeleton
    int rigFrame = -1; // the rig file's frame that is its reference pose; -1: found
    ExportOptions file;
};

// Removes --rig, --rig-frame, --fps, --frames, --units, --up, --root and --root-bone from args into
// options. Returns a one-line message naming the option and its value when one is refused, else
// empty.
QString takeDeliveryOptions(QStringList &args, DeliveryOptions &options);

// The --rig file as the character, null without one; refused with a message naming --rig.
Result<std::shared_ptr<const Character>> deliveryCharacter(const DeliveryOptions &options);

// What of the options a file of outPath's format has no use for (--up for all but FBX, --units
// for glTF, which is always metres), said as a warning line; empty when all of them count.
QString ignoredOptions(const DeliveryOptions &options, const QString &outPath);

// The usage lines for these options.
QString deliveryUsage();

} // namespace ms
