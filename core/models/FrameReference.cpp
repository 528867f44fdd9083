#include "models/FrameReference.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMimeData>

namespace ms {

QString FrameReference::filePath() const
{
    if (database.isEmpty() || QDir::isAbsolutePath(motion))
        return motion;
    return database + u'/' + motion;
}

QMimeData *FrameReference::toMimeData() const
{
    auto *mime = new QMimeData;
    const QJsonObject json{{u"database"_qs, database},
                           {u"motion"_qs, motion},
                           {u"take"_qs, take},
                           {u"frame"_qs, frame}};
    mime->setData(mimeType(), QJsonDocument(json).toJson(QJsonDocument::Compact));
    mime->setText(QDir::toNativeSeparators(filePath()) + u'#' + QString::number(frame));
    return mime;
}

std::optional<FrameReference> FrameReference::fromMimeData(const QMimeData *mime)
{
    if (!mime || !mime->hasFormat(mimeType()))
        return std::nullopt;
    const QJsonObject json = QJsonDocument::fromJson(mime->data(mimeType())).object();
    FrameReference reference;
    reference.database = json.value(u"database"_qs).toString();
    reference.motion = json.value(u"motion"_qs).toString();
    reference.take = json.value(u"take"_qs).toInt();
    reference.frame = json.value(u"frame"_qs).toInt(-1);
    if (!reference.isValid())
        return std::nullopt;
    return reference;
}

} // namespace ms
