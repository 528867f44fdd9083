#include "motion/Skeleton.h"

#include <QCryptographicHash>

#include <stdexcept>

namespace ms {

int Skeleton::addJoint(Joint joint)
{
    if (joint.parent >= jointCount() || joint.parent < -1)
        throw std::invalid_argument("Skeleton::addJoint: parent must precede the child");
    m_joints.push_back(std::move(joint));
    return jointCount() - 1;
}

int Skeleton::indexOf(const QString &name) const
{
    for (int i = 0; i < jointCount(); ++i)
        if (m_joints[i].name == name)
            return i;
    return -1;
}

std::vector<int> Skeleton::children(int index) const
{
    std::vector<int> result;
    for (int i = index + 1; i < jointCount(); ++i)
        if (m_joints[i].parent == index)
            result.push_back(i);
    return result;
}

int Skeleton::depth(int index) const
{
    int d = 0;
    for (int p = m_joints[index].parent; p >= 0; p = m_joints[p].parent)
        ++d;
    return d;
}

std::vector<Eigen::Vector3d> Skeleton::restPositions() const
{
    std::vector<Eigen::Vector3d> positions(m_joints.size());
    std::vector<Eigen::Quaterniond> rotations(m_joints.size());
    for (int i = 0; i < jointCount(); ++i) {
        const Joint &j = m_joints[i];
        if (j.parent < 0) {
            positions[i] = j.offset;
            rotations[i] = j.restRotation;
        } else {
            positions[i] = positions[j.parent] + rotations[j.parent] * j.offset;
            rotations[i] = rotations[j.parent] * j.restRotation;
        }
    }
    return positions;
}

QString Skeleton::signature() const
{
    QCryptographicHash hash(QCryptographicHash::Sha1);
    for (const Joint &j : m_joints) {
        hash.addData(j.name.toUtf8());
        hash.addData(QByteArray::number(j.parent));
        hash.addData(QByteArrayView("/", 1));
    }
    return QString::fromLatin1(hash.result().toHex().left(16));
}

} // namespace ms
