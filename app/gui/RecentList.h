#pragma once

#include <QString>
#include <QStringList>

#include <functional>

class QMenu;
class QWidget;

namespace ms {

// Paths opened last, newest first, at most max, kept in QSettings under key: what File ▸
// Recent Databases and Open Recent Project list. Each path is kept in one spelling (absolute,
// cleaned), so that "data/" and "data" are one entry.
class RecentList
{
public:
    RecentList(QString key, int max) : m_key(std::move(key)), m_max(max) {}

    QStringList list() const;
    void add(const QString &path) const;
    void remove(const QString &path) const;
    void clear() const;

private:
    QString m_key;
    int m_max;
};

// Fills a File menu's recent submenu: an entry per path (greyed with a note when the file or
// folder has gone: a disconnected drive comes back), Remove Missing and Clear Menu. Choosing
// a gone one says so and removes it. The texts are the caller's (its own tr() context).
struct RecentMenuTexts
{
    QString missing;    // "%1 (missing)"
    QString missingTip; // tool tip of a gone entry
    QString goneTitle;  // the message box's title
    QString goneText;   // "%1 is no longer there; …"
    QString removeMissing;
    QString clear;
};

void fillRecentMenu(QMenu *menu, const RecentList &recent, const RecentMenuTexts &texts,
                    const std::function<void(const QString &)> &open, QWidget *dialogParent);

} // namespace ms
