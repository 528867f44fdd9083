#pragma once

#include "motion/Skeleton.h"

#include <Eigen/Geometry>
#include <QString>
#include <QtGlobal>

#include <vector>

namespace ms {

// A skeleton and its animation: per frame, each joint's local translation and rotation.
// Storing every joint's translation (not only the root's) keeps files with animated joint
// translations exact (Bandai Namco BVH, FBX/glTF rigs); the root's is the motion's path.
class Motion
{
public:
    // The most frames x joints a reader will load (about 900 MB): an hour at 120 fps on a
    // 35-joint rig. Larger declared sizes are hostile or broken files, refused before any
    // allocation.
    static constexpr qint64 kMaxSamples = 16'000'000;
    // Nor a take longer than this many seconds (a broken key time, not a capture session).
    static constexpr double kMaxDuration = 3 * 3600.0;

    Motion() = default;
    // A motion of frameCount frames, every frame in the rest pose.
    Motion(Skeleton skeleton, double fps, int frameCount);

    const Skeleton &skeleton() const { return m_skeleton; }
    Skeleton &skeleton() { return m_skeleton; }
    int jointCount() const { return m_skeleton.jointCount(); }
    int frameCount() const { return m_frameCount; }
    double fps() const { return m_fps; }
    void setFps(double fps) { m_fps = fps; }
    // Seconds from the first to the last frame.
    double duration() const { return m_frameCount > 1 ? (m_frameCount - 1) / m_fps : 0.0; }

    const QString &name() const { return m_name; }
    void setName(const QString &name) { m_name = name; }

    Eigen::Quaterniond &rotation(int frame, int joint) { return m_rotations[index(frame, joint)]; }
    const Eigen::Quaterniond &rotation(int frame, int joint) const
    {
        return m_rotations[index(frame, joint)];
    }
    Eigen::Vector3d &translation(int frame, int joint)
    {
        return m_translations[index(frame, joint)];
    }
    const Eigen::Vector3d &translation(int frame, int joint) const
    {
        return m_translations[index(frame, joint)];
    }
    Eigen::Vector3d &rootTranslation(int frame) { return translation(frame, 0); }
    const Eigen::Vector3d &rootTranslation(int frame) const { return translation(frame, 0); }

    // Whether any frame moves this joint's local translation away from its rest offset.
    bool hasAnimatedTranslation(int joint, double tolerance = 1e-6) const;

    // Appends a frame copied from another motion with the same skeleton.
    void appendFrame(const Motion &source, int frame);

    // What its frames take in memory, in bytes.
    qint64 memoryBytes() const
    {
        return qint64(m_rotations.capacity() * sizeof(Eigen::Quaterniond) +
                      m_translations.capacity() * sizeof(Eigen::Vector3d));
    }

private:
    size_t index(int frame, int joint) const
    {
        return static_cast<size_t>(frame) * m_skeleton.jointCount() + joint;
    }

    Skeleton m_skeleton;
    QString m_name;
    double m_fps = 30.0;
    int m_frameCount = 0;
    std::vector<Eigen::Quaterniond> m_rotations;
    std::vector<Eigen::Vector3d> m_translations;
};

} // namespace ms
