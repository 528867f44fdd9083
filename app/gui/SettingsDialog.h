#pragma once

#include <QDialog>

class QComboBox;
class QSpinBox;

namespace ms {

// Edit ▸ Settings: the search's top-K, the size of the Motion Belts in lists and how frames
// are numbered. Accepting stores them (AppSettings); the window applies them.
class SettingsDialog : public QDialog
{
    Q_OBJECT
public:
    explicit SettingsDialog(QWidget *parent = nullptr);

    QSpinBox *topField() const { return m_top; }
    QSpinBox *beltHeightField() const { return m_beltHeight; }
    QComboBox *frameBaseField() const { return m_frameBase; }

    void accept() override;

private:
    QSpinBox *m_top;
    QSpinBox *m_beltHeight;
    QComboBox *m_frameBase;
};

} // namespace ms
