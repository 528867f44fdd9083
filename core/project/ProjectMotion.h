#pragma once

#include "Result.h"
#include "compose/Character.h"
#include "project/Project.h"

#include <memory>

namespace ms {

// The character a project's composition plays on: `rig` when given (a rig file that overrides
// the project's, with rigFrame its reference pose), else the project's own (a rig file, or the
// database clip whose skeleton the clips met on), else the first segment's chosen clip, so that a
// graph of clips of several skeletons still plays on one. Null when the project names none and
// chose nothing.
Result<std::shared_ptr<const Character>> characterOf(const Project &project, ClipLoader clips,
                                                     const QString &rig = {}, int rigFrame = -1);

// The project's composition as it was edited: its graph, with its clips read from the
// project's database folder and put on characterOf(project, ..., rig), evaluated.
Result<Motion> composedMotion(const Project &project, const QString &rig = {}, int rigFrame = -1);

} // namespace ms
