#pragma once

#include <QString>

namespace ms {

// How frames are numbered wherever the user reads them: from 0, as the search JSON and the
// file formats count, or from 1. One setting for the whole application, so the transport bar,
// the 3D view, the Motion Belts and the result lists always name a frame alike. Frames inside
// the program are always counted from 0; only what is shown is shifted.
class FrameNumbering
{
public:
    static int base(); // 0 (default) or 1
    static void setBase(int base);
    static int shown(int frame) { return frame + base(); }
    static QString text(int frame) { return QString::number(shown(frame)); }
};

} // namespace ms
