// Any bytes as an index catalog: opening must refuse or load, never crash or trust garbage.

#include "FuzzSupport.h"
#include "database/MotionDatabase.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ensureApplication();
    const QString path = fuzzFile("sqlite", data, size);
    QFile::remove(path + QStringLiteral("-wal"));
    QFile::remove(path + QStringLiteral("-shm"));
    ms::Result<ms::MotionDatabase> db = ms::MotionDatabase::open(QDir::tempPath(), path);
    if (!db)
        return 0;
    int rows = 0;
    for (const ms::DatabaseMotion &m : db->motions())
        rows += int(m.keyframes.size());
    if (rows != db->keyframeCount())
        __builtin_trap();
    return 0;
}
