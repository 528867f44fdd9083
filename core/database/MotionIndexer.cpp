#include "database/MotionIndexer.h"

#include "analysis/MotionAnalysis.h"
#include "database/Catalog.h"
#include "database/LabelRule.h"
#include "database/MotionDatabase.h"
#include "database/ShippedCatalog.h"
#include "io/MotionFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QThreadPool>
#include <QtConcurrent>

#include <xxhash.h>

#include <filesystem>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(MotionIndexer)
};

struct Job
{
    QString relative;
    QString absolute;
    qint64 size = 0;
    qint64 mtime = 0;
    QString previousHash;
};

struct Outcome
{
    Job job;
    Catalog::FileRecord record;
    std::vector<Catalog::MotionRecord> motions;
    bool sameContent = false; // the hash matched: only the time stamp changed
};

Outcome process(const Job &job, const LabelRule &labels, const KeyframeParameters &parameters)
{
    Outcome out;
    out.job = job;
    out.record.size = job.size;
    out.record.mtime = job.mtime;
    // What could not be read this time (no permission, a read error, a link to nothing) may
    // be readable next time with the same size and time stamp (chmod changes neither): it is
    // recorded with no time stamp, so that the next run tries it again.
    auto unreadable = [&out](const QString &why) {
        out.record.error = why;
        out.record.mtime = 0;
        return out;
    };
    // A device, a pipe or a socket under a motion file's name (a link to /dev/zero) would be
    // read for ever: only regular files are, the others are reported.
    std::error_code failed;
    if (!std::filesystem::is_regular_file(std::filesystem::path(job.absolute.toStdU16String()),
                                          failed))
        return unreadable(Tr::tr("not a regular file (a device, a pipe, a socket or a link to "
                                 "nothing): not read"));
    QFile file(job.absolute);
    if (!file.open(QIODevice::ReadOnly))
        return unreadable(Tr::tr("cannot be read (%1); tried again on the next index run")
                              .arg(file.errorString()));
    // XXH3 rather than a cryptographic hash: it only tells a changed file from a touched one,
    // and at memory speed it adds nothing to a cold index (MD5 took a third of it).
    const QByteArray bytes = file.readAll();
    if (file.error() != QFileDevice::NoError || bytes.size() != file.size())
        return unreadable(Tr::tr("reading stopped after %L1 of %L2 bytes (%3); tried again on "
                                 "the next index run")
                              .arg(bytes.size())
                              .arg(file.size())
                              .arg(file.error() != QFileDevice::NoError ? file.errorString()
                                                                        : Tr::tr("a read error")));
    out.record.hash = QString::number(XXH3_64bits(bytes.constData(), size_t(bytes.size())), 16);
    if (!job.previousHash.isEmpty() && job.previousHash == out.record.hash) {
        out.sameContent = true;
        return out;
    }
    Result<std::vector<Motion>> motions = MotionFile::load(job.absolute, bytes);
    if (!motions) {
        out.record.error = motions.error();
        return out;
    }
    const QString label = labels.labelFor(job.absolute);
    QStringList errors;
    for (size_t take = 0; take < motions->size(); ++take) {
        Result<MotionSummary> summary = analyzeMotion((*motions)[take], parameters);
        if (!summary) {
            errors << summary.error();
            continue;
        }
        out.motions.push_back({job.relative, int(take), label, std::move(*summary)});
    }
    if (out.motions.empty())
        out.record.error =
            errors.isEmpty() ? Tr::tr("no motion in the file") : errors.join(u"; "_qs);
    return out;
}

QString parametersKey(const IndexOptions &o)
{
    return QString::fromUtf8(
        QJsonDocument(QJsonObject{{u"smoothing"_qs, o.keyframes.smoothingSeconds},
                                  {u"min_spacing"_qs, o.keyframes.minSpacing},
                                  {u"max_spacing"_qs, o.keyframes.maxSpacing},
                                  {u"extremes"_qs, o.keyframes.extremePoses},
                                  {u"label_pattern"_qs, o.labelPattern}})
            .toJson(QJsonDocument::Compact));
}

// The parameters key without its label pattern: what relabelling leaves as it was.
QJsonObject withoutLabels(const QString &key)
{
    QJsonObject parameters = QJsonDocument::fromJson(key.toUtf8()).object();
    parameters.remove(u"label_pattern"_qs);
    return parameters;
}

} // namespace

QJsonObject IndexSummary::toJson() const
{
    QJsonArray failed;
    for (const auto &[path, reason] : failures)
        failed.append(QJsonObject{{u"path"_qs, path}, {u"reason"_qs, reason}});
    return {{u"catalog"_qs, catalogPath},
            {u"files"_qs, files},
            {u"read"_qs, read},
            {u"unchanged"_qs, unchanged},
            {u"removed"_qs, removed},
            {u"motions"_qs, motions},
            {u"keyframes"_qs, keyframes},
            {u"keyframes_per_motion"_qs, keyframesPerMotion()},
            {u"megabytes_read"_qs, megabytes},
            {u"seconds"_qs, seconds},
            {u"cancelled"_qs, canceled},
            {u"failures"_qs, failed}};
}

QStringList MotionIndexer::motionFiles(const QString &folder)
{
    QStringList files;
    // Absolute, or a relative folder's files would come out relative to the working folder
    // and then be looked for inside the folder.
    const QString absolute = QFileInfo(folder).absoluteFilePath();
    const QDir root(absolute);
    QStringList patterns;
    for (const QString &suffix : MotionFile::importSuffixes())
        patterns << u"*."_qs + suffix << u"*."_qs + suffix.toUpper();
    // System: devices, pipes, sockets and broken links are listed too, so that they are
    // reported rather than skipped in silence; so are files this user cannot read.
    QDirIterator it(absolute, patterns, QDir::Files | QDir::System, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString relative = root.relativeFilePath(it.next());
        if (!relative.startsWith(u".motionsketch/"_qs))
            files << relative;
    }
    files.sort();
    return files;
}

QStringList MotionIndexer::undecodableMotionFiles(const QString &folder)
{
    namespace fs = std::filesystem;
    QStringList found;
    const fs::path root(QFile::encodeName(QFileInfo(folder).absoluteFilePath()).toStdString());
    QSet<QString> suffixes;
    for (const QString &suffix : MotionFile::importSuffixes())
        suffixes.insert(suffix.toLower());
    std::error_code error;
    // Byte paths, which std::filesystem keeps as they are on disk.
    for (fs::recursive_directory_iterator
             it(root, fs::directory_options::skip_permission_denied, error),
         end;
         !error && it != end; it.increment(error)) {
        const std::string relative = it->path().lexically_relative(root).string();
        if (QByteArrayView(relative).isValidUtf8() || relative.starts_with(".motionsketch/"))
            continue;
        const QString shown = QString::fromUtf8(relative);
        if (suffixes.contains(QFileInfo(shown).suffix().toLower()) && !it->is_directory(error))
            found << shown;
    }
    found.sort();
    return found;
}

Result<IndexSummary> MotionIndexer::index(const QString &folder, const IndexOptions &options,
                                          const ProgressCallback &progress,
                                          const std::atomic<bool> *cancel)
{
    using R = Result<IndexSummary>;
    QElapsedTimer timer;
    timer.start();
    if (!QFileInfo(folder).isDir())
        return R::failure(Tr::tr("%1: no such folder").arg(folder));
    LabelRule labels;
    QString patternError;
    if (!labels.setPattern(options.labelPattern, &patternError))
        return R::failure(Tr::tr("label pattern: %1").arg(patternError));

    IndexSummary summary;
    summary.catalogPath = options.catalogPath.isEmpty()
                              ? ShippedCatalog::refreshCache(folder, parametersKey(options))
                              : options.catalogPath;
    if (Status folderMade = MotionDatabase::ensureCatalogFolder(summary.catalogPath); !folderMade)
        return R::failure(folderMade.error());
    Catalog catalog;
    if (Status opened = catalog.open(summary.catalogPath); !opened) {
        // A file the user named that MotionSketch did not write (a motion file, their notes)
        // is theirs: left as it is.
        if (!options.catalogPath.isEmpty() && !Catalog::isOwn(summary.catalogPath))
            return R::failure(Tr::tr("%1 is not a MotionSketch catalog, so it is not replaced; "
                                     "give --catalog a new file or one MotionSketch made")
                                  .arg(QDir::toNativeSeparators(summary.catalogPath)));
        // Damaged, of another version, or foreign where the catalog belongs: rebuilt from the
        // motion files.
        if (Status rebuilt = catalog.recreate(summary.catalogPath); !rebuilt)
            return R::failure(rebuilt.error());
    }
    // Different keyframe settings or labels make every stored entry stale.
    if (catalog.meta(u"parameters"_qs) != parametersKey(options)) {
        catalog.begin();
        catalog.clearAll();
        catalog.setMeta(u"parameters"_qs, parametersKey(options));
        catalog.setMeta(u"normalizer"_qs, {});
        if (Status s = catalog.commit(); !s)
            return R::failure(s.error());
    }

    const QStringList files = motionFiles(folder);
    const QStringList undecodable = undecodableMotionFiles(folder);
    summary.files = int(files.size() + undecodable.size());
    for (const QString &name : undecodable)
        summary.failures.emplace_back(name, Tr::tr("its path is not valid UTF-8 (\uFFFD stands "
                                                   "for the bytes that are not), so it cannot "
                                                   "be opened: rename it"));
    // A sub-folder this user cannot open hides its files from the listing: it is named, and
    // looked into again on the next run.
    for (QDirIterator dirs(folder,
                           QDir::Dirs | QDir::NoDotAndDotDot | QDir::Hidden | QDir::NoSymLinks,
                           QDirIterator::Subdirectories);
         dirs.hasNext();) {
        const QFileInfo info(dirs.next());
        if (info.isDir() && !info.isSymLink() && (!info.isReadable() || !info.isExecutable()))
            summary.failures.emplace_back(QDir(folder).relativeFilePath(info.filePath()) + u'/',
                                          Tr::tr("a folder that cannot be read (%1): its files "
                                                 "are not indexed; tried again on the next run")
                                              .arg(Tr::tr("no permission")));
    }
    QHash<QString, Catalog::FileRecord> known = catalog.files();
    // Files whose rows are damaged are read again, whatever their size and time stamp say.
    QSet<QString> unsound;
    (void)catalog.motions(&unsound);
    std::vector<Job> jobs;
    const QDir root(folder);
    for (const QString &relative : files) {
        const QFileInfo info(root.filePath(relative));
        Job job{relative,
                info.absoluteFilePath(),
                info.size(),
                info.lastModified().toMSecsSinceEpoch(),
                {}};
        const auto it = known.constFind(relative);
        if (it != known.constEnd()) {
            if (it->size == job.size && it->mtime == job.mtime && !unsound.contains(relative)) {
                ++summary.unchanged;
                if (!it->error.isEmpty())
                    summary.failures.emplace_back(relative, it->error);
                known.erase(it);
                continue;
            }
            if (!unsound.contains(relative))
                job.previousHash = it->hash;
            known.erase(it);
        }
        jobs.push_back(job);
    }
    catalog.begin();
    for (auto it = known.constBegin(); it != known.constEnd(); ++it) {
        catalog.removeFile(it.key());
        ++summary.removed;
    }
    catalog.setMeta(u"complete"_qs, u"0"_qs);
    if (Status s = catalog.commit(); !s)
        return R::failure(s.error());

    // Workers read and analyse continuously; this thread stores their results in order, one
    // transaction per batch, so a kill loses at most the batch being stored.
    QThreadPool pool;
    pool.setMaxThreadCount(options.threads > 0 ? options.threads : QThread::idealThreadCount());
    QFuture<Outcome> future = QtConcurrent::mapped(
        &pool, jobs, [&](const Job &job) { return process(job, labels, options.keyframes); });
    constexpr int kBatch = 64;
    IndexProgress state{0, int(jobs.size()), {}};
    Status stored;
    for (int i = 0; i < int(jobs.size()) && stored; i += kBatch) {
        if (cancel && cancel->load()) {
            summary.canceled = true;
            break;
        }
        catalog.begin();
        const int end = std::min(int(jobs.size()), i + kBatch);
        for (int k = i; k < end && stored; ++k) {
            const Outcome o = future.resultAt(k);
            ++summary.read;
            summary.megabytes += o.job.size / 1e6;
            if (o.sameContent) {
                stored = catalog.touchFile(o.job.relative, o.job.size, o.job.mtime);
                continue;
            }
            if (!o.record.error.isEmpty())
                summary.failures.emplace_back(o.job.relative, o.record.error);
            stored = catalog.storeFile(o.job.relative, o.record, o.motions);
        }
        if (stored)
            stored = catalog.commit();
        state.done = end;
        state.current = jobs[end - 1].relative;
        if (progress && stored)
            progress(state);
    }
    future.cancel();
    future.waitForFinished();
    if (!stored)
        return R::failure(Tr::tr("%1: %2").arg(summary.catalogPath, stored.error()));

    const std::vector<Catalog::MotionRecord> motions = catalog.motions();
    summary.motions = int(motions.size());
    std::vector<FeatureVector> samples;
    for (const Catalog::MotionRecord &m : motions) {
        summary.keyframes += int(m.summary.keyframes.size());
        samples.insert(samples.end(), m.summary.features.begin(), m.summary.features.end());
    }
    if (!summary.canceled) {
        // Normalisation depends on the whole database, so it is redone whenever it changed.
        catalog.begin();
        catalog.setMeta(
            u"normalizer"_qs,
            QString::fromUtf8(QJsonDocument(FeatureNormalizer::fromSamples(samples).toJson())
                                  .toJson(QJsonDocument::Compact)));
        catalog.setMeta(u"complete"_qs, u"1"_qs);
        if (Status s = catalog.commit(); !s)
            return R::failure(s.error());
    }
    std::sort(summary.failures.begin(), summary.failures.end());
    summary.seconds = timer.nsecsElapsed() * 1e-9;
    return summary;
}

std::optional<QString> MotionIndexer::indexedLabelPattern(const QString &catalogPath)
{
    if (!QFileInfo(catalogPath).isFile())
        return std::nullopt;
    Catalog catalog;
    // An index an earlier version wrote still tells: its rebuild keeps the user's labels.
    if (!catalog.open(catalogPath) && !catalog.isOlderVersion())
        return std::nullopt;
    const QJsonObject parameters =
        QJsonDocument::fromJson(catalog.meta(u"parameters"_qs).toUtf8()).object();
    if (parameters.isEmpty())
        return std::nullopt;
    return parameters.value(u"label_pattern"_qs).toString();
}

Result<int> MotionIndexer::relabel(const QString &folder, const IndexOptions &options)
{
    using R = Result<int>;
    LabelRule labels;
    QString patternError;
    if (!labels.setPattern(options.labelPattern, &patternError))
        return R::failure(Tr::tr("label pattern: %1").arg(patternError));
    const QString catalogPath =
        options.catalogPath.isEmpty() ? ShippedCatalog::refreshCache(folder) : options.catalogPath;
    if (!QFileInfo(catalogPath).isFile())
        return R::failure(Tr::tr("%1 is not indexed yet").arg(QDir::toNativeSeparators(folder)));
    Catalog catalog;
    if (Status opened = catalog.open(catalogPath); !opened)
        return R::failure(opened.error());
    const QString key = parametersKey(options);
    if (withoutLabels(catalog.meta(u"parameters"_qs)) != withoutLabels(key))
        return R::failure(Tr::tr("%1 was indexed with other keyframe settings")
                              .arg(QDir::toNativeSeparators(folder)));
    const QDir root(folder);
    const QHash<QString, Catalog::FileRecord> files = catalog.files();
    catalog.begin();
    for (auto it = files.constBegin(); it != files.constEnd(); ++it)
        if (Status s = catalog.setLabel(it.key(), labels.labelFor(root.filePath(it.key()))); !s)
            return R::failure(s.error()); // the transaction is rolled back on close
    catalog.setMeta(u"parameters"_qs, key);
    if (Status s = catalog.commit(); !s)
        return R::failure(s.error());
    int labeled = 0;
    for (const Catalog::MotionRecord &m : catalog.motions())
        labeled += !m.label.isEmpty();
    return labeled;
}

} // namespace ms
