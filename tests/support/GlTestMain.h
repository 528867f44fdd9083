#pragma once

#include <QApplication>
#include <QTest>

#if defined(__SANITIZE_ADDRESS__)
#include <QByteArray>

#include <dlfcn.h>
#include <link.h>
#endif

namespace ms::test {

// Mesa unloads its DRI driver when the last GL display closes, before LeakSanitizer looks: the
// driver's own once-per-process allocations then come from "<unknown module>" and no
// suppression (fuzz/lsan.supp names swrast_dri.so) can match them. Pinning the loaded driver
// keeps them attributable; leaks of ours are still reported. Nothing without ASan.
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

// The main() of a test that shows OpenGL windows (CTest runs it with QT_QPA_PLATFORM=xcb).
// Without an X display the xcb platform aborts before a test could skip: fall back to the
// offscreen platform, where the GL tests skip with their message.
template <class Test> int runGlTests(int argc, char **argv)
{
    if (qgetenv("QT_QPA_PLATFORM") == "xcb" && qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    Test test;
    const int failures = QTest::qExec(&test, argc, argv);
    keepGlDriversLoaded();
    return failures;
}

} // namespace ms::test
