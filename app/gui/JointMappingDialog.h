#pragma once

#include "humanoid/StickFigure.h"
#include "motion/Motion.h"

#include <QDialog>

#include <array>

class QComboBox;
class QLabel;

namespace ms {

// Which of a rig's joints plays each joint of the body, chosen by hand where the rig's names
// and shape do not tell (File ▸ Character… on a rig that is refused). Saved beside the rig as
// its humanoid map file (HumanoidMapFile), which every later use of the rig reads.
class JointMappingDialog : public QDialog
{
    Q_OBJECT
public:
    JointMappingDialog(const Motion &rig, const QString &rigPath, QWidget *parent = nullptr);

    // The joint names in StickJoint order; empty where none is chosen.
    QStringList jointNames() const;
    void setJointNames(const QStringList &names);
    // Writes the map file; says why not (a joint left out, a limb not a chain).
    bool save(QString *why);

private:
    void check();

    const Motion &m_rig;
    QString m_rigPath;
    std::array<QComboBox *, kStickJointCount> m_joints{};
    QLabel *m_problem;
};

} // namespace ms
