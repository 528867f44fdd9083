#pragma once

#include "humanoid/StickFigure.h"

#include <QCache>
#include <QImage>
#include <QObject>
#include <QSet>
#include <QThreadPool>

namespace ms {

// The key pose thumbnails of belt widgets: rendered on a worker thread into images at the
// screen's device pixel ratio, and kept by a key that names the clip, the key pose, the size
// and the ratio, so that a clip shown again, or scrolled back to, is not rendered again.
class MotionBeltThumbnails : public QObject
{
    Q_OBJECT
public:
    explicit MotionBeltThumbnails(QObject *parent = nullptr);
    ~MotionBeltThumbnails() override;

    static QString key(const QString &clipId, int keyframe, const QSize &size,
                       qreal devicePixelRatio);
    // The image under key, or null while it is not rendered.
    const QImage *image(const QString &key) const { return m_cache.object(key); }
    bool contains(const QString &key) const { return m_cache.contains(key); }
    // Renders key pose keyframe into the cache under key, unless it is already on its way.
    void request(const QString &key, int keyframe, const StickPose &pose, const QSize &size,
                 qreal devicePixelRatio);

    // Renders started so far, and those not finished.
    int requested() const { return m_requested; }
    int pending() const { return int(m_pending.size()); }

signals:
    // The image under key is in the cache.
    void rendered(const QString &key, int keyframe);

private:
    QThreadPool m_pool;
    QCache<QString, QImage> m_cache;
    QSet<QString> m_pending;
    int m_requested = 0;
};

} // namespace ms
