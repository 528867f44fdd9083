#include "gui/SettingsDialog.h"

#include "i18n/PhraseBreaks.h"

#include "database/LabelSuggestion.h"
#include "database/MotionDatabase.h"
#include "gui/AppSettings.h"
#include "gui/DatabaseLabels.h"
#include "i18n/Translations.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include <algorithm>

namespace ms {

SettingsDialog::SettingsDialog(QWidget *parent, const MotionDatabase *database)
    : QDialog(parent), m_database(database), m_top(new QSpinBox(this)),
      m_beltHeight(new QSpinBox(this)), m_frameBase(new QComboBox(this)),
      m_language(new QComboBox(this))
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
    if (m_database) {
        m_labelPattern = new QLineEdit(DatabaseLabels::pattern(m_database->folder()), this);
        // The example is one that fits this library's own names, where one does.
        m_labelPattern->setPlaceholderText(
            tr("e.g. %1 (empty: clip.json only)")
                .arg(LabelSuggestion::patternFor(*m_database).value_or(u"^(?<label>[a-z]+)_"_qs)));
        m_labelPattern->setToolTip(
            tr("A regular expression on each file name of %1; its group \"label\" (or its "
               "first group) is the clip's label. Files it does not match take the label of "
               "a clip.json beside them.")
                .arg(QDir::toNativeSeparators(m_database->folder())));
        m_labelPreview = new QLabel(this);
        m_labelPreview->setWordWrap(true);
        form->addRow(tr("Labels of %1:").arg(QDir(m_database->folder()).dirName()), m_labelPattern);
        form->addRow(QString(), m_labelPreview);
        connect(m_labelPattern, &QLineEdit::textChanged, this, &SettingsDialog::updateLabelPreview);
        updateLabelPreview();
    }
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

void SettingsDialog::updateLabelPreview()
{
    const DatabaseLabels::Preview preview =
        DatabaseLabels::preview(m_labelPattern->text(), *m_database);
    if (!preview.error.isEmpty()) {
        m_labelPreview->setText(
            PhraseBreaks::wrapped(tr("Not a valid pattern: %1").arg(preview.error)));
        m_labelPreview->setStyleSheet(u"color: #b3261e"_qs);
        return;
    }
    m_labelPreview->setStyleSheet(QString());
    QString text =
        tr("%L1 of %Ln file(s) get a label", nullptr, preview.total).arg(preview.labeled);
    if (!preview.exampleName.isEmpty())
        text += tr(" (%1 → %2)").arg(preview.exampleName, preview.exampleLabel);
    m_labelPreview->setText(PhraseBreaks::wrapped(text));
}

void SettingsDialog::accept()
{
    if (m_labelPattern) {
        const QString pattern = m_labelPattern->text();
        if (!DatabaseLabels::preview(pattern, *m_database).error.isEmpty()) {
            m_labelPattern->setFocus();
            return; // the preview says what is wrong
        }
        m_labelPatternChanged = pattern != DatabaseLabels::pattern(m_database->folder());
        if (m_labelPatternChanged)
            DatabaseLabels::setPattern(m_database->folder(), pattern);
    }
    AppSettings::setSearchTop(m_top->value());
    AppSettings::setBeltHeight(m_beltHeight->value());
    AppSettings::setFrameBase(m_frameBase->currentData().toInt());
    AppSettings::setLanguage(m_language->currentData().toString());
    QDialog::accept();
}

} // namespace ms
