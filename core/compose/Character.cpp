#include "compose/Character.h"

#include "compose/MotionCut.h"
#include "compose/ReferencePose.h"
#include "compose/Retarget.h"
#include "humanoid/HumanoidMapFile.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QHash>
#include <QMutex>

namespace ms {

QString Character::mapFileFor(const QString &rigPath)
{
    return rigPath + u".humanoid.json"_qs;
}

Result<Character> Character::load(const QString &path, int referenceFrame)
{
    Result<std::vector<Motion>> motions = MotionFile::load(path);
    if (!motions)
        return Result<Character>::failure(motions.error());
    Motion rig = std::move(motions->front());
    if (referenceFrame < kDetectedReference ||
        (referenceFrame > 0 && referenceFrame >= rig.frameCount()))
        return Result<Character>::failure(
            QCoreApplication::translate("Character",
                                        "%1 has no frame %2 to take as its reference pose (it "
                                        "has %3, counted from 0)")
                .arg(QFileInfo(path).fileName())
                .arg(referenceFrame)
                .arg(rig.frameCount()));
    if (referenceFrame > 0)
        rig = *cut(rig, referenceFrame, referenceFrame);
    const QString mapFile = mapFileFor(path);
    Result<Character> character = fromMotion(std::move(rig), QFileInfo(path).absoluteFilePath(), 0,
                                             QFileInfo::exists(mapFile) ? mapFile : QString());
    if (!character)
        return character;
    // The animator's own rig: every clip that is not exactly it is put on it.
    character->m_exactRig = true;
    character->m_referenceFrame = referenceFrame;
    if (referenceFrame == kDetectedReference) {
        ReferencePose reference = detectReferencePose(character->m_rig, character->m_map);
        character->m_rig = std::move(reference.pose);
        character->m_referenceDescription = reference.description();
    } else {
        character->m_referenceDescription = ReferencePose::describe(
            poseKind(worldPositions(character->m_rig, 0), character->m_map), referenceFrame);
    }
    return character;
}

Result<Character> Character::fromMotion(Motion rig, QString path, int take, const QString &mapFile)
{
    if (rig.frameCount() == 0) {
        const QString name = rig.name();
        rig = Motion(rig.skeleton(), rig.fps(), 1); // its rest pose
        rig.setName(name);
    }
    Result<HumanoidMap> map =
        mapFile.isEmpty() ? HumanoidMap::detect(rig) : HumanoidMapFile::read(mapFile, rig);
    if (!map)
        return Result<Character>::failure(
            QCoreApplication::translate("Character", "%1 cannot be the character: it is %2")
                .arg(QFileInfo(path).fileName(), map.error()));
    if (!mapFile.isEmpty())
        HumanoidMap::rememberGiven(rig.skeleton(), *map);
    // Only the reference pose is kept: a rig file's animation says nothing about the motion.
    if (rig.frameCount() > 1)
        rig = *cut(rig, 0, 0);
    Character character(std::move(rig), *map, std::move(path), take);
    character.m_referenceDescription = ReferencePose::describe(PoseKind::Other, 0);
    return character;
}

Result<std::shared_ptr<const Character>> Character::ofClip(const ClipLoader &clips,
                                                           const QString &path, int take)
{
    using R = Result<std::shared_ptr<const Character>>;
    Result<Motion> clip = clips(path, take);
    if (!clip)
        return R::failure(clip.error());
    Result<Character> character = fromMotion(std::move(*clip), path, take);
    if (!character)
        return R::failure(character.error());
    return std::make_shared<const Character>(std::move(*character));
}

bool Character::sameSkeleton(const Motion &motion) const
{
    // Names and parents alone are not an animator's rig: Mixamo's characters share their names,
    // and so does one rig exported in metres and in centimetres. Its bones are as long, in one
    // unit.
    const Skeleton &a = motion.skeleton(), &b = m_rig.skeleton();
    if (a.signature() != b.signature())
        return false;
    // Clips of one capture rig met on one of them keep their own proportions (each clip
    // carries its actor's bone lengths in its translations, and blends go between them).
    if (!m_exactRig)
        return true;
    if (a.metersPerUnit() != b.metersPerUnit())
        return false;
    double longest = 0;
    for (const Joint &j : b.joints())
        longest = std::max(longest, j.offset.norm());
    for (int j = 0; j < a.jointCount(); ++j)
        if ((a.joint(j).offset - b.joint(j).offset).norm() > 1e-4 * longest)
            return false;
    return true;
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
