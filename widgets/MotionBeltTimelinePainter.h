#pragma once

#include "MotionBeltLayout.h"

#include <QCoreApplication>

#include <functional>

class QImage;
class QPainter;
class QPalette;

namespace ms {

// How a belt widget draws its clip: the strip with the clip's body, the matched span, a mark
// for every key pose and the thumbnails that fit; the ruler in seconds or frames over it; and
// over both the selection and the playhead. Where the layout puts things is MotionBeltLayout's
// business; this only paints there.
class MotionBeltTimelinePainter
{
    // The ruler's labels read as the widget's own: one context for the translators.
    Q_DECLARE_TR_FUNCTIONS(ms::MotionBeltWidget)
public:
    // A key pose's thumbnail, or null while it is rendered (and then asked for).
    using Thumbnail = std::function<const QImage *(int keyframe)>;

    MotionBeltTimelinePainter(QPainter &painter, const QPalette &palette,
                              const MotionBeltLayout &layout);

    // selectionFirst < 0: no selection.
    void paint(int playhead, int selectionFirst, int selectionLast, bool timeInFrames,
               const Thumbnail &thumbnail);

private:
    int tickStep(double minPixels, bool timeInFrames) const;
    QString timeLabel(int frame, bool timeInFrames) const;
    void drawRuler(const QRect &ruler, bool timeInFrames);
    void drawStrip(const QRect &strip, int playhead, const Thumbnail &thumbnail);
    void drawSelection(const QRect &ruler, const QRect &strip, int first, int last);
    void drawPlayhead(const QRect &ruler, const QRect &strip, int frame);

    QPainter &m_painter;
    const QPalette &m_palette;
    const MotionBeltLayout &m_layout;
    const MotionBelt &m_belt;
};

} // namespace ms
