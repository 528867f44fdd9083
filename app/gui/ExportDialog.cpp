#include "gui/ExportDialog.h"

#include "i18n/PhraseBreaks.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>

namespace ms {

namespace {

const QString kOptionsKey = u"export/options"_qs;
const QString kFolderKey = u"export/folder"_qs;
const QString kSuffixKey = u"export/suffix"_qs;

bool inside(const QString &folder, const QString &path)
{
    if (folder.isEmpty())
        return false;
    const QString relative = QDir(folder).relativeFilePath(QFileInfo(path).absoluteFilePath());
    return !relative.startsWith(u".."_qs) && QDir::isRelativePath(relative);
}

} // namespace

ExportDialog::ExportDialog(int frames, double fps, const QString &name, QWidget *parent)
    : QDialog(parent), m_frames(std::max(frames, 1)), m_fps(fps), m_path(new QLineEdit(this)),
      m_root(new QComboBox(this)),
      m_rootBone(new QCheckBox(tr("Keep the travel on a root bone"), this)),
      m_units(new QComboBox(this)), m_up(new QComboBox(this)), m_rate(new QDoubleSpinBox(this)),
      m_first(new QSpinBox(this)), m_last(new QSpinBox(this)), m_unitNote(new QLabel(this))
{
    setWindowTitle(tr("Export Composed Motion"));
    auto *browse = new QPushButton(tr("Browse…"), this);
    auto *where = new QHBoxLayout;
    where->addWidget(m_path, 1);
    where->addWidget(browse);
    m_path->setText(name);

    m_root->addItem(tr("As captured"), int(RootMotion::Keep));
    m_root->addItem(tr("Start at the origin, facing forward"), int(RootMotion::Origin));
    m_root->addItem(tr("In place (hips' travel removed)"), int(RootMotion::InPlace));
    m_units->addItem(tr("As the clips have them"), int(ExportOptions::Units::AsIs));
    m_units->addItem(tr("Centimetres"), int(ExportOptions::Units::Centimeters));
    m_units->addItem(tr("Metres"), int(ExportOptions::Units::Meters));
    m_up->addItem(tr("Y up (Maya, MotionBuilder, Unity)"), int(ExportOptions::UpAxis::Y));
    m_up->addItem(tr("Z up (Blender, 3ds Max, Unreal)"), int(ExportOptions::UpAxis::Z));
    m_rate->setRange(1, 1000);
    m_rate->setDecimals(3);
    m_rate->setSuffix(tr(" fps"));
    m_rate->setValue(fps);
    m_first->setRange(0, m_frames - 1);
    m_last->setRange(0, m_frames - 1);
    m_last->setValue(m_frames - 1);
    m_unitNote->setWordWrap(true);

    auto *form = new QFormLayout;
    form->addRow(tr("File:"), where);
    form->addRow(tr("Root motion:"), m_root);
    form->addRow(QString(), m_rootBone);
    form->addRow(tr("Frame rate:"), m_rate);
    auto *range = new QHBoxLayout;
    range->addWidget(m_first);
    range->addWidget(new QLabel(tr("to"), this));
    range->addWidget(m_last);
    form->addRow(tr("Frames:"), range);
    form->addRow(tr("Units:"), m_units);
    form->addRow(QString(), m_unitNote);
    form->addRow(tr("FBX up axis:"), m_up);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);

    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        // Browse... asks before it overwrites; a path typed or kept from last time must too.
        if (QFileInfo::exists(path()) &&
            QMessageBox::question(
                this, tr("Replace the file?"),
                PhraseBreaks::wrapped(
                    tr("%1 exists. Replace it?").arg(QDir::toNativeSeparators(path())))) !=
                QMessageBox::Yes)
            return;
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_path, &QLineEdit::textChanged, this, &ExportDialog::updateEnabled);
    connect(m_root, &QComboBox::currentIndexChanged, this, &ExportDialog::updateEnabled);
    connect(m_first, &QSpinBox::valueChanged, this,
            [this](int first) { m_last->setMinimum(first); });
    updateEnabled();
}

QString ExportDialog::path() const
{
    return m_path->text().trimmed();
}

void ExportDialog::setPath(const QString &path)
{
    m_path->setText(QDir::toNativeSeparators(path));
}

ExportOptions ExportDialog::options() const
{
    ExportOptions o;
    o.root = RootMotion(m_root->currentData().toInt());
    o.rootBone = o.root == RootMotion::InPlace && m_rootBone->isChecked();
    o.units = ExportOptions::Units(m_units->currentData().toInt());
    o.up = ExportOptions::UpAxis(m_up->currentData().toInt());
    // The box shows three decimals: 29.970 is the clip's 29.97, no resampling asked for.
    o.fps = std::abs(m_rate->value() - m_fps) < 0.5e-3 ? 0 : m_rate->value();
    o.firstFrame = m_first->value();
    o.lastFrame = m_last->value() >= m_frames - 1 ? -1 : m_last->value();
    return o;
}

void ExportDialog::setOptions(const ExportOptions &o)
{
    m_root->setCurrentIndex(m_root->findData(int(o.root)));
    m_rootBone->setChecked(o.rootBone);
    m_units->setCurrentIndex(m_units->findData(int(o.units)));
    m_up->setCurrentIndex(m_up->findData(int(o.up)));
    m_rate->setValue(o.fps > 0 ? o.fps : m_fps);
    // A range belongs to the motion it was chosen on: each export starts with the whole one.
    m_first->setValue(0);
    m_last->setValue(m_frames - 1);
    updateEnabled();
}

ExportOptions ExportDialog::lastOptions()
{
    const QJsonObject json =
        QJsonDocument::fromJson(QSettings().value(kOptionsKey).toByteArray()).object();
    const Result<ExportOptions> read = ExportOptions::fromJson(json);
    return read ? *read : ExportOptions();
}

QString ExportDialog::lastFolder(const QString &databaseFolder)
{
    const QString last = QSettings().value(kFolderKey).toString();
    if (!last.isEmpty() && QFileInfo(last).isDir() && !inside(databaseFolder, last))
        return last;
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return !documents.isEmpty() && !inside(databaseFolder, documents) ? documents
                                                                      : QDir::homePath();
}

QString ExportDialog::suggestedPath(const QString &databaseFolder, const QString &name)
{
    const QString suffix = QSettings().value(kSuffixKey).toString().toLower();
    const QFileInfo file(name);
    const bool known = suffix == u"fbx"_qs || suffix == u"bvh"_qs || suffix == u"glb"_qs;
    return QDir(lastFolder(databaseFolder))
        .filePath(known ? file.completeBaseName() + u'.' + suffix : file.fileName());
}

void ExportDialog::remember(const ExportOptions &options, const QString &path)
{
    QSettings().setValue(kOptionsKey,
                         QJsonDocument(options.toJson()).toJson(QJsonDocument::Compact));
    rememberPlace(path);
}

void ExportDialog::rememberPlace(const QString &path)
{
    QSettings settings;
    settings.setValue(kFolderKey, QFileInfo(path).absolutePath());
    settings.setValue(kSuffixKey, QFileInfo(path).suffix().toLower());
}

void ExportDialog::browse()
{
    const QString chosen =
        QFileDialog::getSaveFileName(this, tr("Export Composed Motion"), path(),
                                     tr("FBX (*.fbx);;BVH (*.bvh);;glTF binary (*.glb)"));
    if (!chosen.isEmpty())
        setPath(chosen);
}

void ExportDialog::updateEnabled()
{
    const QString suffix = QFileInfo(path()).suffix();
    const bool metersOnly = !ExportOptions::unitsApplyTo(suffix);
    m_rootBone->setEnabled(RootMotion(m_root->currentData().toInt()) == RootMotion::InPlace);
    m_units->setEnabled(!metersOnly);
    m_up->setEnabled(ExportOptions::upAxisAppliesTo(suffix));
    m_unitNote->setText(metersOnly ? PhraseBreaks::wrapped(tr("glTF is always in metres."))
                                   : QString());
    m_unitNote->setVisible(metersOnly);
}

} // namespace ms
