#include "gui/FolderIndexing.h"

#include "database/ShippedCatalog.h"
#include "gui/DatabaseLabels.h"

#include <QDir>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QtConcurrent>

#include <atomic>

namespace ms {

Result<IndexSummary> FolderIndexing::run(const QString &folder, QWidget *parent)
{
    QProgressDialog progress(tr("Indexing %1…").arg(QDir::toNativeSeparators(folder)), tr("Cancel"),
                             0, 0, parent);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(500);
    std::atomic<bool> cancel = false;
    QFutureWatcher<Result<IndexSummary>> watcher;
    QObject::connect(&progress, &QProgressDialog::canceled, &progress,
                     [&cancel] { cancel = true; });
    QEventLoop wait;
    QObject::connect(&watcher, &QFutureWatcher<Result<IndexSummary>>::finished, &wait,
                     &QEventLoop::quit);
    IndexOptions options;
    watcher.setFuture(QtConcurrent::run([&] {
        // A library's first use starts from the catalog its keeper shipped, labels and all.
        ShippedCatalog::refreshCache(folder);
        options.labelPattern = DatabaseLabels::pattern(folder); // the user's, else the index's
        return MotionIndexer::index(
            folder, options,
            [&progress](const IndexProgress &p) {
                QMetaObject::invokeMethod(&progress, [&progress, p] {
                    progress.setMaximum(p.total);
                    progress.setValue(p.done);
                });
            },
            &cancel);
    }));
    wait.exec();
    progress.close();
    return watcher.result();
}

} // namespace ms
