// BVH text -> Motion -> humanoid map, features, BVH text again.

#include "FuzzSupport.h"
#include "analysis/MotionAnalysis.h"
#include "io/BvhReader.h"
#include "io/BvhWriter.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ensureApplication();
    const QByteArray text(reinterpret_cast<const char *>(data), qsizetype(size));
    ms::Result<ms::Motion> motion = ms::BvhReader::read(text, QStringLiteral("fuzz.bvh"));
    if (!motion)
        return 0;
    (void)ms::analyzeMotion(*motion);
    const QByteArray again = ms::BvhWriter::write(*motion);
    ms::Result<ms::Motion> back = ms::BvhReader::read(again, QStringLiteral("again.bvh"));
    // What we write we must read back, with the same shape.
    if (!back || back->frameCount() != motion->frameCount() ||
        back->jointCount() != motion->jointCount())
        __builtin_trap();
    return 0;
}
