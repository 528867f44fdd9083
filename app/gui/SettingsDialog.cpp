#include "gui/SettingsDialog.h"

#include "gui/AppSettings.h"
#include "i18n/Translations.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QSpinBox>

#include <algorithm>

namespace ms {

SettingsDialog::SettingsDialog(QWidget *parent)
    : QDialog(parent), m_top(new QSpinBox(this)), m_beltHeight(new QSpinBox(this)),
      m_frameBase(new QComboBox(this)), m_language(new QComboBox(this))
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
    m_language->addItem(tr("System"), QString());
    // Each language in its own name, so that it can be found whatever the window speaks.
    for (const QString &language : Translations::available())
        m_language->addItem(Translations::nativeName(language), language);
    m_language->setCurrentIndex(std::max(0, m_language->findData(AppSettings::language())));
    m_language->setToolTip(tr("The language of the window; System follows the computer's"));

    auto *form = new QFormLayout;
    form->addRow(tr("Matching clips per segment:"), m_top);
    form->addRow(tr("Motion Belt size in lists:"), m_beltHeight);
    form->addRow(tr("Number frames:"), m_frameBase);
    form->addRow(tr("Language:"), m_language);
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
    AppSettings::setLanguage(m_language->currentData().toString());
    QDialog::accept();
}

} // namespace ms
