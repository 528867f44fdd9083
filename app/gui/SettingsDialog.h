#pragma once

#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace ms {

class MotionDatabase;

// Edit ▸ Settings: the search's top-K, the size of the Motion Belts in lists, how frames
// are numbered and the interface language. Accepting stores them (AppSettings); the window
// applies them, a new language at once (Translations). With a database open, also the label
// pattern of that database (DatabaseLabels), previewed on its clips as it is typed; an
// invalid pattern keeps the dialog open.
class SettingsDialog : public QDialog
{
    Q_OBJECT
public:
    explicit SettingsDialog(QWidget *parent = nullptr, const MotionDatabase *database = nullptr);

    QSpinBox *topField() const { return m_top; }
    QSpinBox *beltHeightField() const { return m_beltHeight; }
    QComboBox *frameBaseField() const { return m_frameBase; }
    QComboBox *languageField() const { return m_language; }
    // Null without a database.
    QLineEdit *labelPatternField() const { return m_labelPattern; }
    QLabel *labelPreview() const { return m_labelPreview; }
    // Whether accepting changed the database's label pattern (its clips are then relabelled).
    bool labelPatternChanged() const { return m_labelPatternChanged; }

    void accept() override;

private:
    void updateLabelPreview();

    const MotionDatabase *m_database;
    QSpinBox *m_top;
    QSpinBox *m_beltHeight;
    QComboBox *m_frameBase;
    QComboBox *m_language;
    QLineEdit *m_labelPattern = nullptr;
    QLabel *m_labelPreview = nullptr;
    bool m_labelPatternChanged = false;
};

} // namespace ms
