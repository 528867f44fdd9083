#pragma once

#include "motion/Motion.h"

#include <QString>

namespace ms {

// What a motion's lengths are in metres, and how that was found.
struct LengthUnit
{
    double meters = 0.01;
    // True when the file said so; false when the body's size was taken to tell.
    bool declared = false;
    // "cm", "m", "mm", "in" or the factor itself, for messages and `info`.
    QString name() const;
};

// The file's own unit where it declared one, else told from the body (legs, trunk and neck as
// bodyHeight() measures, about 1.45 m for an adult): metres where that makes 0.5 to 4 m,
// centimetres where it makes 0.5 to 4 m in centimetres (any character from a toddler to a
// giant stays as its file has it), else whichever of millimetres, inches and CMU's units
// comes nearest an adult. So an adult in inches (57 units) reads as a small figure in
// centimetres: the one case a body cannot tell, and rarer than small characters in centimetres.
// A motion that is no humanoid and declares nothing is taken to be in centimetres.
LengthUnit lengthUnitOf(const Motion &motion);

// The motion with every length (offsets, translations) multiplied by factor.
Motion scaled(const Motion &motion, double factor);

// The figure's height above its lowest joint at the first frame, in the motion's units: what
// a user calls the character's size.
double standingHeight(const Motion &motion);

} // namespace ms
