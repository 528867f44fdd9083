#include "database/LabelRule.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

namespace ms {

bool LabelRule::setPattern(const QString &pattern, QString *error)
{
    QRegularExpression re(pattern);
    if (!re.isValid()) {
        if (error)
            *error = re.errorString();
        m_pattern = QRegularExpression();
        return false;
    }
    m_pattern = pattern.isEmpty() ? QRegularExpression() : re;
    return true;
}

QString LabelRule::labelFor(const QString &path) const
{
    const QFileInfo info(path);
    if (!m_pattern.pattern().isEmpty()) {
        const QRegularExpressionMatch match = m_pattern.match(info.completeBaseName());
        if (match.hasMatch()) {
            const QString named = match.captured(u"label"_qs);
            return named.isEmpty() ? match.captured(match.lastCapturedIndex() > 0 ? 1 : 0) : named;
        }
    }
    QFile sidecar(info.path() + u'/' + info.completeBaseName() + u".json"_qs);
    if (sidecar.size() > 0 && sidecar.size() < (1 << 20) && sidecar.open(QIODevice::ReadOnly)) {
        const QJsonValue label =
            QJsonDocument::fromJson(sidecar.readAll()).object().value(u"label"_qs);
        if (label.isString())
            return label.toString();
    }
    return {};
}

} // namespace ms
