#include "gui/RecentList.h"

#include "i18n/PhraseBreaks.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

namespace ms {

namespace {

QString normalized(const QString &path)
{
    return QDir::cleanPath(QFileInfo(path).absoluteFilePath());
}

} // namespace

QStringList RecentList::list() const
{
    QStringList paths = QSettings().value(m_key).toStringList();
    while (paths.size() > m_max)
        paths.removeLast();
    return paths;
}

void RecentList::add(const QString &path) const
{
    QStringList paths = list();
    paths.removeAll(normalized(path));
    paths.prepend(normalized(path));
    while (paths.size() > m_max)
        paths.removeLast();
    QSettings().setValue(m_key, paths);
}

void RecentList::remove(const QString &path) const
{
    QStringList paths = list();
    paths.removeAll(normalized(path));
    QSettings().setValue(m_key, paths);
}

void RecentList::clear() const
{
    QSettings().remove(m_key);
}

void fillRecentMenu(QMenu *menu, const RecentList &recent, const RecentMenuTexts &texts,
                    const std::function<void(const QString &)> &open, QWidget *dialogParent)
{
    menu->clear();
    menu->setToolTipsVisible(true);
    const auto refill = [=] { fillRecentMenu(menu, recent, texts, open, dialogParent); };
    const QStringList paths = recent.list();
    bool missing = false;
    for (const QString &path : paths) {
        const bool there = QFileInfo::exists(path);
        missing = missing || !there;
        const QString shown = QDir::toNativeSeparators(path);
        QAction *action = menu->addAction(there ? shown : texts.missing.arg(shown));
        QObject::connect(action, &QAction::triggered, dialogParent, [=] {
            if (QFileInfo::exists(path)) {
                open(path);
                return;
            }
            QMessageBox::information(dialogParent, texts.goneTitle,
                                     PhraseBreaks::wrapped(texts.goneText.arg(shown)));
            recent.remove(path);
            refill();
        });
        action->setEnabled(there);
        action->setToolTip(there ? path : texts.missingTip);
    }
    menu->addSeparator();
    QAction *removeMissing = menu->addAction(texts.removeMissing);
    QObject::connect(removeMissing, &QAction::triggered, dialogParent, [=] {
        for (const QString &path : recent.list())
            if (!QFileInfo::exists(path))
                recent.remove(path);
        refill();
    });
    removeMissing->setEnabled(missing);
    QAction *clear = menu->addAction(texts.clear);
    QObject::connect(clear, &QAction::triggered, dialogParent, [=] {
        recent.clear();
        refill();
    });
    clear->setEnabled(!paths.isEmpty());
}

} // namespace ms
