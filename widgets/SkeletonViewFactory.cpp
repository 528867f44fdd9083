#include "SkeletonViewFactory.h"

#include "GlSkeletonView.h"
#include "GlSkeletonViewport.h"
#include "SkeletonView.h"

#include <QGuiApplication>
#include <QLoggingCategory>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

namespace ms {

namespace {
Q_LOGGING_CATEGORY(viewLog, "motionsketch.view")

QString probe(bool *ok)
{
    *ok = false;
    const QString platform = QGuiApplication::platformName();
    if (qEnvironmentVariableIntValue("MOTIONSKETCH_NO_GL") != 0)
        return QStringLiteral("MOTIONSKETCH_NO_GL is set");
    // These platforms draw widgets into memory; a GL widget there shows nothing even when a
    // context can be made.
    if (platform == u"offscreen" || platform == u"minimal")
        return QStringLiteral("the %1 platform shows no OpenGL").arg(platform);
    QOpenGLContext context;
    context.setFormat(GlSkeletonView::surfaceFormat());
    if (!context.create())
        return QStringLiteral("no OpenGL context could be created");
    const QSurfaceFormat format = context.format();
    if (format.version() < qMakePair(3, 3) || format.renderableType() != QSurfaceFormat::OpenGL)
        return QStringLiteral("OpenGL %1.%2 is below the 3.3 the viewport needs")
            .arg(format.majorVersion())
            .arg(format.minorVersion());
    QOffscreenSurface surface;
    surface.setFormat(format);
    surface.create();
    if (!context.makeCurrent(&surface))
        return QStringLiteral("the OpenGL context cannot be made current");
    const auto *renderer =
        reinterpret_cast<const char *>(context.functions()->glGetString(GL_RENDERER));
    const QString name = renderer ? QString::fromLatin1(renderer) : QStringLiteral("unknown");
    context.doneCurrent();
    *ok = true;
    return QStringLiteral("OpenGL %1.%2 on %3")
        .arg(format.majorVersion())
        .arg(format.minorVersion())
        .arg(name);
}
} // namespace

bool glViewportAvailable(QString *why)
{
    static bool ok = false;
    static const QString reason = probe(&ok);
    if (why)
        *why = reason;
    return ok;
}

SkeletonViewport *createSkeletonView(QWidget *parent, QString *why)
{
    QString reason;
    const bool gl = glViewportAvailable(&reason);
    if (why)
        *why = reason;
    if (gl) {
        qCInfo(viewLog, "3D view: OpenGL viewport (%s)", qPrintable(reason));
        return new GlSkeletonViewport(parent);
    }
    qCInfo(viewLog, "3D view: QPainter view, because %s", qPrintable(reason));
    return new SkeletonView(parent);
}

} // namespace ms
