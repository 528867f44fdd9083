#pragma once

#include <QDialog>

class QComboBox;
class QSpinBox;

namespace ms {

// Edit ▸ Settings: the search's top-K, the size of the Motion Belts in lists, how frames
// are numbered and the interface language. Accepting stores them (AppSettings); the window
// applies them, a new language at once (Translations).
class SettingsDialog : public QDialog
{
    Q_OBJECT
public:
    explicit SettingsDialog(QWidget *parent = nullptr);

    QSpinBox *topField() const { return m_top; }
    QSpinBox *beltHeightField() const { return m_beltHeight; }
    QComboBox *frameBaseField() const { return m_frameBase; }
    QComboBox *languageField() const { return m_language; }

    void accept() override;

private:
    QSpinBox *m_top;
    QSpinBox *m_beltHeight;
    QComboBox *m_frameBase;
    QComboBox *m_language;
};

} // namespace ms
