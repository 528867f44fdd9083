#include "cli/Cli.h"
#include "cli/DeliveryOptions.h"

#include "compose/Character.h"
#include "io/MotionFile.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace ms {

int Cli::convert(const QStringList &arguments)
{
    QStringList args = arguments;
    int take = 0;
    QString takeText;
    if (!takeOption(args, u"--take"_qs, takeText))
        return fail(QCoreApplication::translate("Cli", "--take needs a value"));
    DeliveryOptions delivery;
    if (const QString why = takeDeliveryOptions(args, delivery); !why.isEmpty())
        return fail(why);
    bool ok = true;
    if (!takeText.isEmpty() && ((take = takeText.toInt(&ok) - 1) < 0 || !ok))
        return fail(QCoreApplication::translate("Cli", "--take counts from 1"));
    if (args.size() != 2)
        return fail(QCoreApplication::translate("Cli", "convert takes IN and OUT"));
    const QString in = args[0], outPath = args[1];
    // Written over its own input, a take would be lost if anything went wrong, and is changed
    // even when nothing does.
    if (QFileInfo::exists(outPath) &&
        QFileInfo(outPath).canonicalFilePath() == QFileInfo(in).canonicalFilePath())
        return fail(QCoreApplication::translate(
                        "Cli", "%1 is the file being converted: write the result elsewhere")
                        .arg(outPath));
    if (const QString why = exportProblem(outPath); !why.isEmpty())
        return fail(why);
    if (const QString note = ignoredOptions(delivery, outPath); !note.isEmpty())
        err() << "motionsketch-cli: " << note << Qt::endl;

    Result<std::vector<Motion>> motions = MotionFile::load(in);
    if (!motions)
        return fail(motions.error());
    if (take >= int(motions->size()))
        return fail(
            QCoreApplication::translate("Cli", "%1 holds %2 takes").arg(in).arg(motions->size()));
    Motion motion = std::move((*motions)[take]);
    const Result<std::shared_ptr<const Character>> character = deliveryCharacter(delivery);
    if (!character)
        return fail(character.error());
    if (*character) {
        Result<Motion> onRig = (*character)->playing(motion);
        if (!onRig)
            return fail(onRig.error());
        onRig->setName(motion.name());
        motion = std::move(*onRig);
    }
    Motion written;
    const Status status = MotionFile::save(motion, outPath, delivery.file, &written);
    if (!status)
        return fail(status.error());
    return reportWritten(
        outPath, written,
        {{u"input"_qs, in}, {u"rig"_qs, delivery.rig}, {u"options"_qs, delivery.file.toJson()}});
}

} // namespace ms
