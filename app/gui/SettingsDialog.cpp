#include "gui/SettingsDialog.h"

#include "gui/AppSettings.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QSpinBox>

namespace ms {

SettingsDialog::SettingsDialog(QWidget *parent)
    : QDialog(parent), m_top(new QSpinBox(this)), m_beltHeight(new QSpinBox(this)),
      m_frameBase(new QComboBox(this))
{
    setWindowTitle(tr("Settings"));
    m_top->setRange(1, 500);
    m_top->setValue(AppSettings::searchTop());
    m_top->setToolTip(tr("How many matching clips each segment's search lists"));
    m_beltHeight->setRange(32, 160);
    m_beltHeight->setSuffix(tr(" px"));
    m_beltHeight->setValue(AppSettings::beltHeight());
    m_beltHeight->setToolTip(tr("Height of the Motion Belts in the result and database lists"));
    m_frameBase->addItem(tr("From 0 (as files and the search JSON count)"), 0);
    m_frameBase->addItem(tr("From 1"), 1);
    m_frameBase->setCurrentIndex(AppSettings::frameBase());
    m_frameBase->setToolTip(tr("How frames are numbered everywhere in the window"));

    auto *form = new QFormLayout;
    form->addRow(tr("Matching clips per segment:"), m_top);
    form->addRow(tr("Motion Belt size in lists:"), m_beltHeight);
    form->addRow(tr("Number frames:"), m_frameBase);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

void SettingsDialog::accept()
{
    AppSettings::setSearchTop(m_top->value());
    AppSettings::setBeltHeight(m_beltHeight->value());
    AppSettings::setFrameBase(m_frameBase->currentData().toInt());
    QDialog::accept();
}

} // namespace ms
