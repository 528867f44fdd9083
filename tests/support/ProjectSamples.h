#pragma once

#include "project/Project.h"

#include <QString>

namespace ms::test {

// A project that needs no motion data: the walk-then-punch sketch of tests/data/sketches, a
// database folder (which need not exist), results lists of `results` entries per segment, one
// chosen per segment, a Clip -> Concatenate -> Output graph and UI state. Marked saved at
// projectPath. Shared by test_recovery and its child process, so that both can build the
// project that any step of the child's loop autosaved.
Project sampleProject(const QString &databaseFolder, const QString &projectPath, int results = 100);

// The child's edit number `step` (from 1): a stroke added, a choice and the playhead changed.
// Deterministic, and every value survives the project file's print precision.
void mutateProject(Project &project, int step);

// The first difference between two projects (sketch and graph through their JSON forms, the
// rest field by field), or empty when they are equal.
QString projectDifference(const Project &a, const Project &b);

} // namespace ms::test
