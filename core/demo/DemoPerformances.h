#pragma once

#include "motion/Motion.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace ms {

// The built-in demo library: eight actions (walk, run, jump, punch, kick, wave, bow, squat)
// in three styles, performed by the Puppet from key poses and gait cycles written here, so
// that the app works out of the box with no fetched data. Each clip faces its own direction,
// which is what a view-independent search has to cope with.
struct DemoClip
{
    QString action; // also the clip's label
    QString style;
    Motion motion;
};

class DemoPerformances
{
public:
    static QStringList actions();
    static QStringList styles();
    // One performance; an unknown action or style gives an empty motion.
    static Motion perform(const QString &action, const QString &style);
    static std::vector<DemoClip> all();
};

} // namespace ms
