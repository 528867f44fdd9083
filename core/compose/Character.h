#pragma once

#include "Result.h"
#include "graph/ClipLoader.h"
#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <QString>

#include <memory>

namespace ms {

// The rig found motions are put on: an animator's own character (any humanoid rig file, with
// or without animation, in any rest pose), or, where clips of several skeletons meet in one
// composition, the skeleton of one of them. Its one frame is its reference pose.
class Character
{
public:
    // For load(): the rig's reference pose is found (ReferencePose.h) rather than given.
    static constexpr int kDetectedReference = -1;

    // Reads the rig's first take; a file that is no humanoid is refused with the reason. A
    // hand-made map beside it (mapFileFor) completes or corrects what its names and shape say.
    // referenceFrame: the frame of the file that is the rig's reference pose (a T-pose frame of
    // an animated rig file), or kDetectedReference: its first frame or rest pose, whichever is a
    // T- or A-pose.
    static Result<Character> load(const QString &path, int referenceFrame = kDetectedReference);
    static Result<Character> fromMotion(Motion rig, QString path, int take = 0,
                                        const QString &mapFile = {});
    // The skeleton of a clip read through `clips` (a database clip's path and take), shared: what
    // clips of several skeletons meet on when no character is chosen.
    static Result<std::shared_ptr<const Character>> ofClip(const ClipLoader &clips,
                                                           const QString &path, int take);
    // Where a rig's hand-made humanoid map is kept: "hero.fbx.humanoid.json" beside "hero.fbx".
    static QString mapFileFor(const QString &rigPath);

    const Motion &rig() const { return m_rig; }
    // Where it came from: a rig file, or a database clip (relative to the database's folder).
    const QString &path() const { return m_path; }
    int take() const { return m_take; }
    // As asked for: a frame of the rig file, or kDetectedReference.
    int referenceFrame() const { return m_referenceFrame; }
    // The pose the rig has here, in words: "T-pose (rest pose)", "frame 12".
    const QString &referenceDescription() const { return m_referenceDescription; }
    QString name() const { return m_rig.name(); }
    const HumanoidMap &humanoid() const { return m_map; }

    // The source motion played by this character: retargeted (Retarget.h), or as it is when it
    // already has the character's skeleton (for a rig file, its names and bone lengths; for a
    // database clip's skeleton, its names).
    Result<Motion> playing(const Motion &source) const;
    bool sameSkeleton(const Motion &motion) const;

private:
    Character(Motion rig, HumanoidMap map, QString path, int take)
        : m_rig(std::move(rig)), m_map(map), m_path(std::move(path)), m_take(take)
    {
    }

    Motion m_rig;
    HumanoidMap m_map;
    bool m_exactRig = false; // a rig file's: the same names are not enough to be it
    int m_referenceFrame = 0;
    QString m_referenceDescription;
    QString m_path;
    int m_take = 0;
};

// A loader whose clips come out on the character: each clip is read through `base` and
// retargeted once (kept for the loader's lifetime, shared by its copies).
ClipLoader loaderOnto(ClipLoader base, std::shared_ptr<const Character> character);

} // namespace ms
