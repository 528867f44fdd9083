#include "project/ProjectMotion.h"

#include <QCoreApplication>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(Project)
};

} // namespace

Result<std::shared_ptr<const Character>> characterOf(const Project &project, ClipLoader clips,
                                                     const QString &rig, int rigFrame)
{
    using R = Result<std::shared_ptr<const Character>>;
    const QString file = rig.isEmpty() ? project.character().file : rig;
    if (!file.isEmpty()) {
        Result<Character> character =
            Character::load(file, rig.isEmpty() ? project.character().referenceFrame : rigFrame);
        if (!character)
            return R::failure(character.error());
        return std::make_shared<const Character>(std::move(*character));
    }
    if (!project.character().databaseClip.isEmpty())
        return Character::ofClip(clips, project.character().databaseClip, project.character().take);
    for (const ProjectSegment &segment : project.segments())
        if (segment.chosen)
            return Character::ofClip(clips, segment.chosen->path, segment.chosen->take);
    return std::shared_ptr<const Character>();
}

Result<Motion> composedMotion(const Project &project, const QString &rig, int rigFrame)
{
    using R = Result<Motion>;
    if (project.graph().nodes().empty())
        return R::failure(Tr::tr("the project has no composition yet (Generate Motion makes one)"));
    auto cache = std::make_shared<ClipCache>(project.databaseFolder());
    const ClipLoader clips = [cache](const QString &path, int take) {
        return cache->load(path, take);
    };
    const Result<std::shared_ptr<const Character>> character =
        characterOf(project, clips, rig, rigFrame);
    if (!character)
        return R::failure(character.error());
    MotionGraph graph = project.graph();
    graph.setLoader(loaderOnto(clips, *character));
    const GraphEvaluation evaluated = graph.evaluate();
    if (!evaluated.ok())
        return R::failure(evaluated.error);
    return evaluated.result->motion;
}

} // namespace ms
