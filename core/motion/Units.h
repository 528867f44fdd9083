#pragma once

#include "motion/Motion.h"

#include <QString>

namespace ms {

// What a motion's lengths are in metres, and how that was found.
struct LengthUnit
{
    double metres = 0.01;
    // True when the file said so; false when the body's size was taken to tell.
    bool declared = false;
    // "cm", "m", "mm", "in" or the factor itself, for messages and `info`.
    QString name() const;
};

// The file's own unit where it declared one, else the one of metres, centimetres, millimetres
// and inches that makes the figure a human size (legs, trunk and neck together about 1.45 m, as
// bodyHeight() measures; from 0.5 m to 4 m, any size a character is drawn at, is taken at
// face value in metres). BVH has no unit and its writers use all of these; a body says which.
// A motion that is no humanoid and declares nothing is taken to be in centimetres.
LengthUnit lengthUnitOf(const Motion &motion);

// The motion with every length (offsets, translations) multiplied by factor.
Motion scaled(const Motion &motion, double factor);

// The figure's height above its lowest joint at the first frame, in the motion's units: what
// a user calls the character's size.
double standingHeight(const Motion &motion);

} // namespace ms
