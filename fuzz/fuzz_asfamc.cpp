// An ASF and an AMC, split at the first NUL byte of the input.

#include "FuzzSupport.h"
#include "analysis/MotionAnalysis.h"
#include "io/AsfAmcReader.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ensureApplication();
    const uint8_t *split = static_cast<const uint8_t *>(memchr(data, 0, size));
    const size_t asfSize = split ? size_t(split - data) : size;
    const QString asf = fuzzFile("asf", data, asfSize);
    const QString amc =
        split ? fuzzFile("amc", split + 1, size - asfSize - 1) : fuzzFile("amc", data, 0);
    ms::Result<ms::Motion> motion = ms::readAsfAmc(asf, amc);
    if (motion)
        (void)ms::analyzeMotion(*motion);
    return 0;
}
