#include "cli/Cli.h"

#include "io/MotionFile.h"
#include "motion/Resample.h"

#include <QCoreApplication>

namespace ms {

int Cli::convert(const QStringList &arguments)
{
    QStringList args = arguments;
    int take = 0;
    double fps = 0;
    QString takeText, fpsText;
    if (!takeOption(args, u"--take"_qs, takeText) || !takeOption(args, u"--fps"_qs, fpsText))
        return fail(QCoreApplication::translate("Cli", "--take and --fps need a value"));
    bool ok = true;
    if (!takeText.isEmpty() && ((take = takeText.toInt(&ok) - 1) < 0 || !ok))
        return fail(QCoreApplication::translate("Cli", "--take counts from 1"));
    if (!fpsText.isEmpty() && (!(fps = fpsText.toDouble(&ok)) || !ok || fps <= 0 || fps > 1000))
        return fail(
            QCoreApplication::translate("Cli", "--fps must be a frame rate between 0 and 1000"));
    if (args.size() != 2)
        return fail(QCoreApplication::translate("Cli", "convert takes IN and OUT"));
    const QString in = args[0], outPath = args[1];
    if (const QString why = exportProblem(outPath); !why.isEmpty())
        return fail(why);

    Result<std::vector<Motion>> motions = MotionFile::load(in);
    if (!motions)
        return fail(motions.error());
    if (take >= int(motions->size()))
        return fail(
            QCoreApplication::translate("Cli", "%1 holds %2 takes").arg(in).arg(motions->size()));
    Motion motion = std::move((*motions)[take]);
    if (fps > 0)
        motion = resampled(motion, fps);
    const Status status = MotionFile::save(motion, outPath);
    if (!status)
        return fail(status.error());
    if (json())
        printJson({{u"input"_qs, in},
                   {u"output"_qs, outPath},
                   {u"frames"_qs, motion.frameCount()},
                   {u"fps"_qs, motion.fps()},
                   {u"joints"_qs, motion.jointCount()}});
    else
        err() << QCoreApplication::translate("Cli", "wrote %1: %2 frames at %3 fps, %4 joints")
                     .arg(outPath)
                     .arg(motion.frameCount())
                     .arg(motion.fps())
                     .arg(motion.jointCount())
              << Qt::endl;
    return 0;
}

} // namespace ms
