#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QString>

namespace ms {

// Acclaim ASF/AMC (the CMU motion capture database), which assimp does not read.
//
// The motion gets one joint for the root, one per ASF bone placed where the bone starts (the
// tip of its parent bone) and named like the bone, and an end site "<bone>_end" at the tip of
// every leaf bone, so that hands, feet and the head top exist as joints. Lengths stay in the
// ASF's units: CMU's BVH conversions use the same numbers.

// The .asf for an .amc: the same base name, else CMU's "01_01.amc" -> "01.asf", else the only
// .asf in the folder. Empty if none fits.
QString findAsfForAmc(const QString &amcPath);

// AMC files carry no frame rate; CMU captured at 120 fps.
Result<Motion> readAsfAmc(const QString &asfPath, const QString &amcPath, double fps = 120.0);

} // namespace ms
