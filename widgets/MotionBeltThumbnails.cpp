#include "MotionBeltThumbnails.h"

#include "MotionBeltPainter.h"

#include <QFutureWatcher>
#include <QtConcurrent>

#include <algorithm>

namespace ms {

MotionBeltThumbnails::MotionBeltThumbnails(QObject *parent)
    : QObject(parent), m_cache(64 * 1024) // KiB of thumbnails
{
    m_pool.setMaxThreadCount(1); // a stick figure renders in well under a millisecond
}

MotionBeltThumbnails::~MotionBeltThumbnails()
{
    m_pool.clear();
    m_pool.waitForDone();
}

QString MotionBeltThumbnails::key(const QString &clipId, int keyframe, const QSize &size,
                                  qreal devicePixelRatio)
{
    return u"%1|%2|%3x%4@%5"_qs.arg(clipId)
        .arg(keyframe)
        .arg(size.width())
        .arg(size.height())
        .arg(devicePixelRatio);
}

void MotionBeltThumbnails::request(const QString &key, int keyframe, const StickPose &pose,
                                   const QSize &size, qreal devicePixelRatio)
{
    if (m_pending.contains(key))
        return;
    m_pending.insert(key);
    ++m_requested;
    auto *watcher = new QFutureWatcher<QImage>(this);
    connect(watcher, &QFutureWatcher<QImage>::finished, this, [this, watcher, key, keyframe] {
        watcher->deleteLater();
        m_pending.remove(key);
        const QImage image = watcher->result();
        m_cache.insert(key, new QImage(image), std::max<qsizetype>(1, image.sizeInBytes() / 1024));
        emit rendered(key, keyframe);
    });
    watcher->setFuture(
        QtConcurrent::run(&m_pool, &MotionBeltPainter::renderPose, pose, size, devicePixelRatio));
}

} // namespace ms
