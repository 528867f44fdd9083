#pragma once

#include <QByteArray>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <unistd.h>

// Readers that take paths get the fuzz input through a file of this process's own.
inline QString fuzzFile(const char *suffix, const uint8_t *data, size_t size)
{
    const QString path =
        QDir::tempPath() +
        QStringLiteral("/motionsketch-fuzz-%1.%2").arg(getpid()).arg(QLatin1String(suffix));
    QFile f(path);
    if (f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        f.write(reinterpret_cast<const char *>(data), qint64(size));
    return path;
}

// Qt's string and file machinery wants an application object.
inline void ensureApplication()
{
    static int argc = 1;
    static char name[] = "fuzz";
    static char *argv[] = {name, nullptr};
    static QCoreApplication *app = new QCoreApplication(argc, argv);
    (void)app;
}
