#include "compose/Character.h"

#include "compose/Retarget.h"
#include "humanoid/HumanoidMapFile.h"
#include "io/MotionFile.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QHash>
#include <QMutex>

namespace ms {

QString Character::mapFileFor(const QString &rigPath)
{
    return rigPath + u".humanoid.json"_qs;
}

Result<Character> Character::load(const QString &path)
{
    Result<std::vector<Motion>> motions = MotionFile::load(path);
    if (!motions)
        return Result<Character>::failure(motions.error());
    const QString mapFile = mapFileFor(path);
    return fromMotion(std::move(motions->front()), QFileInfo(path).absoluteFilePath(), 0,
                      QFileInfo::exists(mapFile) ? mapFile : QString());
}

Result<Character> Character::fromMotion(Motion rig, QString path, int take, const QString &mapFile)
{
    if (rig.frameCount() == 0)
        rig = Motion(rig.skeleton(), rig.fps(), 1);
    Result<HumanoidMap> map =
        mapFile.isEmpty() ? HumanoidMap::detect(rig) : HumanoidMapFile::read(mapFile, rig);
    if (!map)
        return Result<Character>::failure(
            QCoreApplication::translate("Character", "%1 cannot be the character: it is %2")
                .arg(QFileInfo(path).fileName(), map.error()));
    // Only the reference pose is kept: a rig file's animation says nothing about the motion.
    if (rig.frameCount() > 1) {
        Motion first(rig.skeleton(), rig.fps(), 0);
        first.setName(rig.name());
        first.appendFrame(rig, 0);
        rig = std::move(first);
    }
    return Character(std::move(rig), *map, std::move(path), take);
}

bool Character::sameSkeleton(const Motion &motion) const
{
    return motion.skeleton().signature() == m_rig.skeleton().signature();
}

Result<Motion> Character::playing(const Motion &source) const
{
    if (sameSkeleton(source))
        return source;
    return retargeted(source, m_rig, &m_map);
}

ClipLoader loaderOnto(ClipLoader base, std::shared_ptr<const Character> character)
{
    if (!character)
        return base;
    struct Cache
    {
        QMutex mutex;
        QHash<QPair<QString, int>, std::shared_ptr<const Motion>> clips;
    };
    auto cache = std::make_shared<Cache>();
    return [base = std::move(base), character, cache](const QString &path,
                                                      int take) -> Result<Motion> {
        {
            QMutexLocker lock(&cache->mutex);
            if (const auto found = cache->clips.constFind({path, take});
                found != cache->clips.constEnd())
                return **found;
        }
        Result<Motion> source = base(path, take);
        if (!source)
            return source;
        Result<Motion> onCharacter = character->playing(*source);
        if (!onCharacter)
            return onCharacter;
        QMutexLocker lock(&cache->mutex);
        cache->clips.insert({path, take}, std::make_shared<const Motion>(*onCharacter));
        return onCharacter;
    };
}

} // namespace ms
