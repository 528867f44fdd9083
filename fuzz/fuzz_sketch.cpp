// Sketch file JSON -> Sketch -> JSON again, which must read back with the same shape.

#include "FuzzSupport.h"
#include "sketch/SketchFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ensureApplication();
    const QByteArray json(reinterpret_cast<const char *>(data), qsizetype(size));
    const ms::Result<ms::Sketch> sketch = ms::SketchFile::parse(json, QStringLiteral("fuzz.json"));
    if (!sketch)
        return 0;
    (void)sketch->effectiveSegments();
    const ms::Result<ms::Sketch> back = ms::SketchFile::parse(ms::SketchFile::toJson(*sketch));
    // What we write we must read back: rounding to print precision may not push a value out
    // of range or lose a point, a stroke, a keyframe, joints, trails or segments.
    if (!back || back->keyframes.size() != sketch->keyframes.size() ||
        back->pointCount() != sketch->pointCount() || back->segments != sketch->segments)
        __builtin_trap();
    for (size_t k = 0; k < sketch->keyframes.size(); ++k)
        if (back->keyframes[k].strokes.size() != sketch->keyframes[k].strokes.size() ||
            back->keyframes[k].joints.has_value() != sketch->keyframes[k].joints.has_value() ||
            back->keyframes[k].trails.size() != sketch->keyframes[k].trails.size())
            __builtin_trap();
        else
            for (size_t t = 0; t < sketch->keyframes[k].trails.size(); ++t)
                if (back->keyframes[k].trails[t].joint != sketch->keyframes[k].trails[t].joint ||
                    back->keyframes[k].trails[t].points.size() !=
                        sketch->keyframes[k].trails[t].points.size())
                    __builtin_trap();
    return 0;
}
