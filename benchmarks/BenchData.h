#pragma once

#include <QDir>
#include <QString>

// The unpacked ../shared/data folder for a benchmark: its first argument, else
// $MOTIONSKETCH_DATA, else ~/.cache/motionsketch-data.
inline QString benchDataRoot(int argc, char *argv[])
{
    QString root =
        argc > 1 ? QString::fromLocal8Bit(argv[1]) : qEnvironmentVariable("MOTIONSKETCH_DATA");
    if (root.isEmpty())
        root = QDir::homePath() + u"/.cache/motionsketch-data"_qs;
    return root;
}
