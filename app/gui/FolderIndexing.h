#pragma once

#include "Result.h"
#include "database/MotionIndexer.h"

#include <QCoreApplication>

class QWidget;

namespace ms {

// Indexes a motion folder (new or changed files only, the labels by the folder's pattern,
// DatabaseLabels) on a worker thread, behind a window-modal progress dialog that can cancel
// (the index then holds what was done). The event loop turns meanwhile, so the window
// repaints and the dialog appears only when indexing takes a while.
class FolderIndexing
{
    Q_DECLARE_TR_FUNCTIONS(FolderIndexing)
public:
    static Result<IndexSummary> run(const QString &folder, QWidget *parent);
};

} // namespace ms
