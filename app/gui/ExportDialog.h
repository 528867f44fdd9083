#pragma once

#include "io/ExportOptions.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace ms {

// Compose ▸ Export Composed Motion: where the file goes and how it is written (ExportOptions,
// the same as the command line's). Opens with the options and folder used last, never inside
// the motion database (writing into the mocap library is easy to do and hard to notice).
class ExportDialog : public QDialog
{
    Q_OBJECT
public:
    // frames: the composed motion's length, for the range; name: the suggested file name.
    ExportDialog(int frames, double fps, const QString &name, QWidget *parent = nullptr);

    QString path() const;
    void setPath(const QString &path);
    ExportOptions options() const;
    void setOptions(const ExportOptions &options);

    // What the next export starts from; remember() keeps them when one is written.
    static ExportOptions lastOptions();
    static QString lastFolder(const QString &databaseFolder);
    // Where a file called `name` ("composed.fbx") is suggested: in lastFolder(), in the format
    // last exported (a user who exports glTF gets .glb again, not .fbx every time).
    static QString suggestedPath(const QString &databaseFolder, const QString &name);
    static void remember(const ExportOptions &options, const QString &path);
    // The folder and format of an export made without these options (File ▸ Export Motion).
    static void rememberPlace(const QString &path);

private:
    void browse();
    void updateEnabled();

    int m_frames;
    double m_fps;
    QLineEdit *m_path;
    QComboBox *m_root;
    QCheckBox *m_rootBone;
    QComboBox *m_units;
    QComboBox *m_up;
    QDoubleSpinBox *m_rate;
    QSpinBox *m_first;
    QSpinBox *m_last;
    QLabel *m_unitNote;
};

} // namespace ms
