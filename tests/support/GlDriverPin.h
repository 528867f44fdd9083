#pragma once

// Mesa unloads its DRI driver when the last GL display closes, before LeakSanitizer looks: the
// driver's own once-per-process allocations then come from "<unknown module>" and no
// suppression (fuzz/lsan.supp names swrast_dri.so) can match them. Tests that show an OpenGL
// window call this after their tests, before QApplication goes: the loaded driver stays, its
// allocations stay attributable, and leaks of ours are still reported. Nothing without ASan.

#if defined(__SANITIZE_ADDRESS__)
#include <QByteArray>

#include <dlfcn.h>
#include <link.h>
#endif

namespace ms::test {

inline void keepGlDriversLoaded()
{
#if defined(__SANITIZE_ADDRESS__)
    dl_iterate_phdr(
        [](dl_phdr_info *info, size_t, void *) {
            const QByteArray path(info->dlpi_name);
            if (path.endsWith("_dri.so"))
                dlopen(path.constData(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
#endif
}

} // namespace ms::test
