// Bytes handed to assimp as FBX, glTF binary or Collada (the first byte picks which), through
// our importer, which must turn whatever assimp returns into a sane Motion or a message.

#include "FuzzSupport.h"
#include "analysis/MotionAnalysis.h"
#include "io/MotionFile.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ensureApplication();
    if (size < 1)
        return 0;
    static const char *const suffixes[] = {"fbx", "glb", "dae", "gltf"};
    const QString path = fuzzFile(suffixes[data[0] % 4], data + 1, size - 1);
    ms::Result<std::vector<ms::Motion>> motions = ms::MotionFile::load(path);
    if (!motions)
        return 0;
    for (const ms::Motion &m : *motions) {
        for (int f = 0; f < m.frameCount(); ++f)
            for (int j = 0; j < m.jointCount(); ++j)
                if (!m.translation(f, j).allFinite() || !m.rotation(f, j).coeffs().allFinite())
                    __builtin_trap(); // non-finite values must be refused at import
        (void)ms::analyzeMotion(m);
    }
    return 0;
}
