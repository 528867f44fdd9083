#include "SidePalette.h"

namespace ms {

QColor SidePalette::of(int side, Ground ground)
{
    const bool paper = ground == Ground::Paper;
    if (side > 0)
        return paper ? QColor(40, 110, 225) : QColor(90, 150, 255);
    if (side < 0)
        return paper ? QColor(215, 55, 50) : QColor(255, 110, 90);
    return paper ? QColor(60, 60, 62) : QColor(225, 225, 225);
}

int sideOf(StickJoint joint)
{
    const QString name = stickJointName(joint);
    return name.startsWith(u"Left") ? 1 : name.startsWith(u"Right") ? -1 : 0;
}

} // namespace ms
