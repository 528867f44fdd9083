#include "gui/DatabaseLabels.h"

#include "database/LabelRule.h"
#include "database/LabelSuggestion.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QVariantMap>

#include <algorithm>

namespace ms {

namespace {

const QString kKey = QStringLiteral("database/labelPatterns");

// One spelling per folder, so that "data/" and "data" share their pattern.
QString normalized(const QString &folder)
{
    return QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
}

} // namespace

QString DatabaseLabels::pattern(const QString &folder)
{
    const QVariantMap patterns = QSettings().value(kKey).toMap();
    const auto it = patterns.constFind(normalized(folder));
    if (it != patterns.constEnd())
        return it->toString();
    return MotionIndexer::indexedLabelPattern(MotionDatabase::catalogPathFor(folder))
        .value_or(QString());
}

void DatabaseLabels::setPattern(const QString &folder, const QString &pattern)
{
    QSettings settings;
    QVariantMap patterns = settings.value(kKey).toMap();
    patterns.insert(normalized(folder), pattern);
    settings.setValue(kKey, patterns);
}

std::optional<QString> DatabaseLabels::adoptSuggestion(const MotionDatabase &database)
{
    const QString folder = database.folder();
    if (QSettings().value(kKey).toMap().contains(normalized(folder)) || !pattern(folder).isEmpty())
        return std::nullopt;
    const std::optional<QString> suggested = LabelSuggestion::forUnlabelled(database);
    if (suggested)
        setPattern(folder, *suggested);
    return suggested;
}

DatabaseLabels::Preview DatabaseLabels::preview(const QString &pattern,
                                                const MotionDatabase &database)
{
    Preview preview;
    LabelRule rule;
    if (!rule.setPattern(pattern, &preview.error))
        return preview;
    // Every file once (takes share their file's label); a few thousand names are quick.
    const QDir root(database.folder());
    QString last;
    for (const DatabaseMotion &motion : database.motions()) {
        if (motion.path == last)
            continue;
        last = motion.path;
        ++preview.total;
        const QString label = rule.labelFor(root.filePath(motion.path));
        if (label.isEmpty())
            continue;
        ++preview.labeled;
        if (preview.exampleName.isEmpty()) {
            preview.exampleName = QFileInfo(motion.path).completeBaseName();
            preview.exampleLabel = label;
        }
    }
    return preview;
}

Result<int> DatabaseLabels::relabel(const QString &folder)
{
    IndexOptions options;
    options.labelPattern = pattern(folder);
    return MotionIndexer::relabel(folder, options);
}

} // namespace ms
