#include "gui/JointMappingDialog.h"

#include "i18n/PhraseBreaks.h"

#include "compose/Character.h"
#include "humanoid/HumanoidMap.h"
#include "humanoid/HumanoidMapFile.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace ms {

JointMappingDialog::JointMappingDialog(const Motion &rig, const QString &rigPath, QWidget *parent)
    : QDialog(parent), m_rig(rig), m_rigPath(rigPath), m_problem(new QLabel(this))
{
    setWindowTitle(tr("Map the Joints of %1").arg(QFileInfo(rigPath).fileName()));
    auto *intro = new QLabel(
        PhraseBreaks::wrapped(tr("Choose which of the rig's joints plays each joint of the body. "
                                 "The choice is saved beside the rig and used whenever it is.")),
        this);
    intro->setWordWrap(true);
    auto *form = new QFormLayout;
    QStringList names{QString()};
    for (const Joint &j : rig.skeleton().joints())
        if (!j.endSite)
            names << j.name;
    for (int i = 0; i < kStickJointCount; ++i) {
        m_joints[size_t(i)] = new QComboBox(this);
        m_joints[size_t(i)]->addItems(names);
        connect(m_joints[size_t(i)], &QComboBox::currentIndexChanged, this,
                &JointMappingDialog::check);
        form->addRow(stickJointName(StickJoint(i)) + u':', m_joints[size_t(i)]);
    }
    m_problem->setWordWrap(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        QString why;
        if (save(&why))
            accept();
        else
            m_problem->setText(PhraseBreaks::wrapped(why));
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(m_problem);
    layout->addWidget(buttons);
    if (const Result<HumanoidMap> detected = HumanoidMap::detect(rig))
        setJointNames(detected->jointNames(rig.skeleton()));
    check();
}

QStringList JointMappingDialog::jointNames() const
{
    QStringList names;
    for (const QComboBox *box : m_joints)
        names << box->currentText();
    return names;
}

void JointMappingDialog::setJointNames(const QStringList &names)
{
    for (int i = 0; i < kStickJointCount && i < names.size(); ++i)
        m_joints[size_t(i)]->setCurrentText(names[i]);
}

void JointMappingDialog::check()
{
    const QStringList names = jointNames();
    QString problem;
    for (int i = 0; i < kStickJointCount && problem.isEmpty(); ++i)
        if (names[i].isEmpty())
            problem = tr("Choose a joint for %1.").arg(stickJointName(StickJoint(i)));
    if (problem.isEmpty())
        if (const Result<HumanoidMap> map = HumanoidMap::fromJointNames(m_rig.skeleton(), names);
            !map)
            problem = map.error();
    m_problem->setText(PhraseBreaks::wrapped(problem));
}

bool JointMappingDialog::save(QString *why)
{
    const Result<HumanoidMap> map = HumanoidMap::fromJointNames(m_rig.skeleton(), jointNames());
    if (!map) {
        *why = map.error();
        return false;
    }
    if (const Status written =
            HumanoidMapFile::write(Character::mapFileFor(m_rigPath), *map, m_rig.skeleton());
        !written) {
        *why = written.error();
        return false;
    }
    return true;
}

} // namespace ms
