#include "database/SyntheticDatabase.h"

#include <QRandomGenerator>

namespace ms {

MotionDatabase syntheticDatabase(int keyframes, quint32 seed)
{
    QRandomGenerator rng(seed);
    std::vector<DatabaseMotion> motions;
    std::vector<float> features(size_t(keyframes / 10) * 10 * kFeatureCount);
    for (float &f : features)
        f = float(rng.generateDouble() * 1.2 - 0.1);
    motions.reserve(size_t(keyframes / 10));
    for (int i = 0; i < keyframes / 10; ++i) {
        DatabaseMotion m;
        m.path = QStringLiteral("synthetic/%1.bvh").arg(i);
        m.frames = 135;
        m.fps = 30;
        for (int k = 0; k < 10; ++k)
            m.keyframes.push_back(k * 15);
        motions.push_back(std::move(m));
    }
    return MotionDatabase::fromMemory(std::move(motions), std::move(features), FeatureNormalizer());
}

} // namespace ms
