#include "gui/AppSettings.h"

#include "i18n/Translations.h"

#include <QSettings>

#include <algorithm>

namespace ms {

namespace {

const QString kTop = QStringLiteral("search/top");
const QString kBeltHeight = QStringLiteral("view/beltHeight");
const QString kFrameBase = QStringLiteral("view/frameBase");
const QString kLanguage = QStringLiteral("view/language");

} // namespace

int AppSettings::searchTop()
{
    return std::clamp(QSettings().value(kTop, kDefaultSearchTop).toInt(), 1, 500);
}

void AppSettings::setSearchTop(int top)
{
    QSettings().setValue(kTop, std::clamp(top, 1, 500));
}

int AppSettings::beltHeight()
{
    return std::clamp(QSettings().value(kBeltHeight, kDefaultBeltHeight).toInt(), 32, 160);
}

void AppSettings::setBeltHeight(int pixels)
{
    QSettings().setValue(kBeltHeight, std::clamp(pixels, 32, 160));
}

int AppSettings::frameBase()
{
    return QSettings().value(kFrameBase, 0).toInt() == 1 ? 1 : 0;
}

void AppSettings::setFrameBase(int base)
{
    QSettings().setValue(kFrameBase, base == 1 ? 1 : 0);
}

QString AppSettings::language()
{
    const QString language = QSettings().value(kLanguage).toString();
    return Translations::available().contains(language) ? language : QString();
}

void AppSettings::setLanguage(const QString &language)
{
    QSettings().setValue(kLanguage,
                         Translations::available().contains(language) ? language : QString());
}

} // namespace ms
