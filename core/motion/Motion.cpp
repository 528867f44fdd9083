#include "motion/Motion.h"

#include <stdexcept>

namespace ms {

Motion::Motion(Skeleton skeleton, double fps, int frameCount)
    : m_skeleton(std::move(skeleton)), m_fps(fps), m_frameCount(frameCount)
{
    if (frameCount < 0 || fps <= 0)
        throw std::invalid_argument("Motion: frame count and frame rate must be positive");
    const int joints = m_skeleton.jointCount();
    m_rotations.resize(static_cast<size_t>(frameCount) * joints);
    m_translations.resize(static_cast<size_t>(frameCount) * joints);
    for (int f = 0; f < frameCount; ++f) {
        for (int j = 0; j < joints; ++j) {
            m_rotations[index(f, j)] = m_skeleton.joint(j).restRotation;
            m_translations[index(f, j)] = m_skeleton.joint(j).offset;
        }
    }
}

bool Motion::hasAnimatedTranslation(int joint, double tolerance) const
{
    const Eigen::Vector3d &offset = m_skeleton.joint(joint).offset;
    for (int f = 0; f < m_frameCount; ++f)
        if ((translation(f, joint) - offset).cwiseAbs().maxCoeff() > tolerance)
            return true;
    return false;
}

void Motion::appendFrame(const Motion &source, int frame)
{
    if (source.jointCount() != jointCount())
        throw std::invalid_argument("Motion::appendFrame: skeletons differ");
    for (int j = 0; j < jointCount(); ++j) {
        m_rotations.push_back(source.rotation(frame, j));
        m_translations.push_back(source.translation(frame, j));
    }
    ++m_frameCount;
}

} // namespace ms
