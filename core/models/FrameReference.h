#pragma once

#include <QString>

#include <optional>

class QMimeData;

namespace ms {

// One frame of one clip, as it travels by drag and drop (from a Motion Belt or the database
// browser to the storyboard) or from a "use this pose" menu: the database folder, the clip's
// path in it, the take and the frame (from 0). A clip opened as a file of its own has no
// database and an absolute path.
struct FrameReference
{
    QString database;
    QString motion;
    int take = 0;
    int frame = 0;

    static QString mimeType() { return QStringLiteral("application/x-motionsketch-frame"); }

    bool isValid() const { return !motion.isEmpty() && frame >= 0; }
    // The motion file on disk.
    QString filePath() const;
    // A new QMimeData (the caller owns it): the reference as JSON under mimeType(), and a
    // line of text for applications that take only text.
    QMimeData *toMimeData() const;
    static std::optional<FrameReference> fromMimeData(const QMimeData *mime);
    bool operator==(const FrameReference &) const = default;
};

} // namespace ms
