#pragma once

#include <QString>

namespace ms {

// The user's preferences, kept in QSettings: one place for their keys, defaults and ranges.
class AppSettings
{
public:
    static constexpr int kDefaultSearchTop = 20;
    static constexpr int kDefaultBeltHeight = 64;

    // How many clips each segment's search ranks.
    static int searchTop();
    static void setSearchTop(int top);
    // The height of the Motion Belts in the result and database lists (pixels).
    static int beltHeight();
    static void setBeltHeight(int pixels);
    // Frames are shown counted from 0 (default, as the search JSON) or 1 (FrameNumbering).
    static int frameBase();
    static void setFrameBase(int base);
    // The interface language: empty for the system's locale, else a code of
    // Translations::available() ("en", "ja").
    static QString language();
    static void setLanguage(const QString &language);
};

} // namespace ms
