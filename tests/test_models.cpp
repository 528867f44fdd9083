// The item models of core/models on a real Bandai Namco index: what each row says, the roles
// the views draw from, filtering and sorting through the proxy, resets when the database
// changes, and QAbstractItemModelTester watching every model while that happens.

#include "TestData.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "io/MotionFile.h"
#include "models/ClipFilterModel.h"
#include "models/FrameNumbering.h"
#include "models/FrameReference.h"
#include "models/ModelRoles.h"
#include "models/MotionBelt.h"
#include "models/MotionLibraryModel.h"
#include "models/PoseKeyframe.h"
#include "models/SearchResultsModel.h"
#include "models/SegmentsModel.h"
#include "search/Query.h"
#include "sketch/SketchRecognizer.h"

#include <QAbstractItemModelTester>
#include <QFileInfo>
#include <QMimeData>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace ms;

namespace {

const QString kBandaiLabels = u"^dataset-\\d+_(?<label>[^_]+)_"_qs;

// A library of every step-th Bandai clip, indexed into dir.
std::shared_ptr<const MotionDatabase> indexBandai(const QTemporaryDir &dir, int step, int offset)
{
    const QStringList bandai = test::bandaiFiles();
    for (int i = offset; i < bandai.size(); i += step)
        if (!QFile::copy(bandai[i], dir.filePath(QFileInfo(bandai[i]).fileName())))
            return nullptr;
    IndexOptions options;
    options.labelPattern = kBandaiLabels;
    options.catalogPath = dir.filePath(u".catalog.sqlite"_qs);
    if (!MotionIndexer::index(dir.path(), options))
        return nullptr;
    Result<MotionDatabase> db = MotionDatabase::open(dir.path(), options.catalogPath);
    return db ? std::make_shared<const MotionDatabase>(std::move(*db)) : nullptr;
}

// Why two belts differ, or empty when they are the same.
QString beltDifference(const MotionBelt &a, const MotionBelt &b)
{
    if (a.frames != b.frames || a.frameCount != b.frameCount || a.fps != b.fps)
        return u"frames"_qs;
    if (a.spanStart != b.spanStart || a.spanEnd != b.spanEnd)
        return u"span %1–%2, not %3–%4"_qs.arg(a.spanStart)
            .arg(a.spanEnd)
            .arg(b.spanStart)
            .arg(b.spanEnd);
    if (a.views != b.views)
        return u"views"_qs;
    if (a.poses.size() != b.poses.size())
        return u"%1 poses, not %2"_qs.arg(a.poses.size()).arg(b.poses.size());
    for (size_t k = 0; k < a.poses.size(); ++k)
        for (int j = 0; j < kStickJointCount; ++j)
            if (a.poses[k][j] != b.poses[k][j])
                return u"pose %1"_qs.arg(k);
    return {};
}

// The database's own belt of a result's clip, with the result's span.
MotionBelt beltOf(const MotionDatabase &database, const SearchResult &result)
{
    MotionBelt belt = MotionBelt::ofDatabaseMotion(database, result.motion);
    belt.spanStart = result.startFrame;
    belt.spanEnd = result.endFrame;
    return belt;
}

// Whether every row has its belt; asks for every row's, as a view showing them all would.
bool beltsReady(const QAbstractItemModel &model)
{
    bool ready = true;
    for (int row = 0; row < model.rowCount(); ++row)
        ready = !model.index(row, 0).data(BeltRole).value<MotionBelt>().poses.empty() && ready;
    return ready;
}

// The top results of a search of database for the key poses 1–3 of its clip `target`.
std::vector<SearchResult> searchForClip(const MotionDatabase &database, int target)
{
    const DatabaseMotion &clip = database.motion(target);
    if (clip.keyframes.size() < 4)
        return {};
    const Result<Motion> motion = MotionFile::loadFirst(database.folder() + u'/' + clip.path);
    if (!motion)
        return {};
    const Result<Query> query =
        Query::fromMotion(*motion, {clip.keyframes[1], clip.keyframes[2], clip.keyframes[3]});
    if (!query)
        return {};
    SearchOptions options;
    options.top = 10;
    return SearchEngine::search(database, *query, options);
}

} // namespace

class TestModels : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void libraryRowsAndRoles();
    void librarySortsAndFiltersThroughTheProxy();
    void libraryResetsOnDatabaseChange();
    void resultsModelRanksAndSpans();
    void resultBeltsAreBuiltOnceOffTheUiThread();
    void modelsGoWhileTheirBeltsAreBuilt();
    void segmentsModelKeepsRowsAndResults();
    void frameReferenceTravelsAsMime();
    void poseBecomesAnEditableKeyframe();

private:
    QTemporaryDir m_dirA, m_dirB;
    std::shared_ptr<const MotionDatabase> m_a, m_b;
};

void TestModels::initTestCase()
{
    MS_REQUIRE_DATA(test::bandaiFolder());
    m_a = indexBandai(m_dirA, 40, 0);
    m_b = indexBandai(m_dirB, 97, 5);
    QVERIFY(m_a && m_b);
    QVERIFY(m_a->motionCount() > 50);
    QVERIFY(m_b->motionCount() > 20 && m_b->motionCount() != m_a->motionCount());
}

void TestModels::libraryRowsAndRoles()
{
    MotionLibraryModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 0);
    model.setDatabase(m_a);
    QCOMPARE(model.rowCount(), m_a->motionCount());
    QCOMPARE(model.columnCount(), int(MotionLibraryModel::ColumnCount));
    for (int row : {0, model.rowCount() / 2, model.rowCount() - 1}) {
        const DatabaseMotion &clip = m_a->motion(row);
        auto cell = [&](int column, int role = Qt::DisplayRole) {
            return model.index(row, column).data(role);
        };
        QCOMPARE(cell(MotionLibraryModel::Name).toString(),
                 QFileInfo(clip.path).completeBaseName());
        QVERIFY(!clip.label.isEmpty());
        QCOMPARE(cell(MotionLibraryModel::Label).toString(), clip.label);
        QVERIFY2(clip.path.contains(u'_' + clip.label + u'_'), qPrintable(clip.path));
        QCOMPARE(cell(MotionLibraryModel::Frames).toInt(), clip.frames);
        QCOMPARE(cell(MotionLibraryModel::Duration, SortRole).toDouble(), clip.frames / clip.fps);
        QVERIFY(cell(MotionLibraryModel::Duration).toString().endsWith(u" s"_qs));
        QCOMPARE(cell(MotionLibraryModel::Fps, SortRole).toDouble(), 30.0);
        QCOMPARE(cell(MotionLibraryModel::Name, PathRole).toString(), clip.path);
        QCOMPARE(cell(MotionLibraryModel::Name, FolderRole).toString(), m_a->folder());
        QCOMPARE(cell(MotionLibraryModel::Name, MotionIndexRole).toInt(), row);
        const QString summary = cell(MotionLibraryModel::Name, SummaryRole).toString();
        QVERIFY2(summary.contains(clip.label) && summary.contains(u'\n'), qPrintable(summary));
        // The belt holds the clip's key poses, as the database keeps them, once built.
        QTRY_VERIFY(!cell(MotionLibraryModel::Name, BeltRole).value<MotionBelt>().poses.empty());
        const QVariant beltData = cell(MotionLibraryModel::Name, BeltRole);
        QVERIFY(beltData.canConvert<MotionBelt>());
        const MotionBelt belt = beltData.value<MotionBelt>();
        QCOMPARE(belt.frames, clip.keyframes);
        QCOMPARE(belt.poses.size(), clip.keyframes.size());
        QCOMPARE(belt.frameCount, clip.frames);
        QCOMPARE(belt.spanStart, -1);
        QCOMPARE(belt.poses.front()[toIndex(StickJoint::Head)],
                 m_a->keyframePose(clip.firstKeyframe)[toIndex(StickJoint::Head)]);
        QVERIFY2(beltDifference(belt, MotionBelt::ofDatabaseMotion(*m_a, row)).isEmpty(),
                 qPrintable(beltDifference(belt, MotionBelt::ofDatabaseMotion(*m_a, row))));
        QCOMPARE(model.belt(row).frames, clip.keyframes);
        // The default frame is one of its key poses.
        const int frame = cell(MotionLibraryModel::Name, FrameRole).toInt();
        QVERIFY(std::find(clip.keyframes.begin(), clip.keyframes.end(), frame) !=
                clip.keyframes.end());
        QVERIFY(model.flags(model.index(row, 0)) & Qt::ItemIsDragEnabled);
    }
    QCOMPARE(model.headerData(MotionLibraryModel::Label, Qt::Horizontal).toString(), u"Label"_qs);
}

void TestModels::librarySortsAndFiltersThroughTheProxy()
{
    MotionLibraryModel model;
    model.setDatabase(m_a);
    ClipFilterModel proxy;
    proxy.setSourceModel(&model);
    proxy.setFilterColumns(MotionLibraryModel::Name, MotionLibraryModel::Label);
    QAbstractItemModelTester tester(&proxy, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(proxy.rowCount(), model.rowCount());

    // Duration sorts as a number, both ways.
    proxy.sort(MotionLibraryModel::Duration, Qt::AscendingOrder);
    double previous = -1;
    for (int r = 0; r < proxy.rowCount(); ++r) {
        const double d = proxy.index(r, MotionLibraryModel::Duration).data(SortRole).toDouble();
        QVERIFY2(d >= previous, qPrintable(QString::number(r)));
        previous = d;
    }
    QVERIFY(previous > proxy.index(0, MotionLibraryModel::Duration).data(SortRole).toDouble());
    proxy.sort(MotionLibraryModel::Frames, Qt::DescendingOrder);
    for (int r = 1; r < proxy.rowCount(); ++r)
        QVERIFY(proxy.index(r - 1, MotionLibraryModel::Frames).data().toInt() >=
                proxy.index(r, MotionLibraryModel::Frames).data().toInt());
    proxy.sort(MotionLibraryModel::Label, Qt::AscendingOrder);
    for (int r = 1; r < proxy.rowCount(); ++r)
        QVERIFY(proxy.index(r - 1, MotionLibraryModel::Label).data().toString().toLower() <=
                proxy.index(r, MotionLibraryModel::Label).data().toString().toLower());

    // A label filters to the clips of that label; the label's words in any case.
    int walks = 0;
    for (const DatabaseMotion &m : m_a->motions())
        walks += m.label == u"walk"_qs;
    QVERIFY(walks > 0 && walks < model.rowCount());
    proxy.setFilterText(u"WALK"_qs);
    int walking = 0; // "walk" is also part of other labels' names ("walk-left", ...)
    for (const DatabaseMotion &m : m_a->motions())
        walking += m.label.contains(u"walk"_qs, Qt::CaseInsensitive) ||
                   QFileInfo(m.path).completeBaseName().contains(u"walk"_qs, Qt::CaseInsensitive);
    QCOMPARE(proxy.rowCount(), walking);
    QVERIFY(proxy.rowCount() >= walks);
    for (int r = 0; r < proxy.rowCount(); ++r)
        QVERIFY(proxy.index(r, MotionLibraryModel::Name).data().toString().contains(u"walk"_qs));
    // Every word must match: a name's number narrows it to one clip.
    const QString one = proxy.index(0, MotionLibraryModel::Name).data().toString();
    proxy.setFilterText(u"walk "_qs + one.section(u'_', -1));
    QVERIFY(proxy.rowCount() >= 1 && proxy.rowCount() < walking);
    proxy.setFilterText(u"no-such-clip"_qs);
    QCOMPARE(proxy.rowCount(), 0);
    proxy.setFilterText({});
    QCOMPARE(proxy.rowCount(), model.rowCount());
    // The proxy's rows map back to the database's clips.
    const QModelIndex first = proxy.index(0, 0);
    QCOMPARE(first.data(PathRole).toString(),
             m_a->motion(first.data(MotionIndexRole).toInt()).path);
}

void TestModels::libraryResetsOnDatabaseChange()
{
    MotionLibraryModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    ClipFilterModel proxy;
    proxy.setSourceModel(&model);
    proxy.setFilterText(u"walk"_qs);
    model.setDatabase(m_a);
    QSignalSpy resets(&model, &QAbstractItemModel::modelReset);
    model.setDatabase(m_b);
    QCOMPARE(resets.count(), 1);
    QCOMPARE(model.rowCount(), m_b->motionCount());
    QCOMPARE(model.index(0, 0).data(FolderRole).toString(), m_b->folder());
    for (int r = 0; r < proxy.rowCount(); ++r)
        QVERIFY(proxy.index(r, 0).data().toString().contains(u"walk"_qs, Qt::CaseInsensitive));
    model.setDatabase(nullptr);
    QCOMPARE(model.rowCount(), 0);
    QCOMPARE(proxy.rowCount(), 0);
}

void TestModels::resultsModelRanksAndSpans()
{
    // Search the database for one of its own clips' key poses: it comes first.
    const int target = m_a->motionCount() / 3;
    const DatabaseMotion &clip = m_a->motion(target);
    QVERIFY(clip.keyframes.size() >= 4);
    const Result<Motion> motion = MotionFile::loadFirst(m_a->folder() + u'/' + clip.path);
    QVERIFY(motion);
    const Result<Query> query =
        Query::fromMotion(*motion, {clip.keyframes[1], clip.keyframes[2], clip.keyframes[3]});
    QVERIFY(query);
    SearchOptions options;
    options.top = 10;
    std::vector<SearchResult> results = SearchEngine::search(*m_a, *query, options);
    QCOMPARE(int(results.size()), 10);
    QCOMPARE(results.front().motion, target);

    SearchResultsModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setResults(m_a, results);
    QCOMPARE(model.rowCount(), 10);
    QCOMPARE(model.columnCount(), int(SearchResultsModel::ColumnCount));
    QCOMPARE(model.index(0, SearchResultsModel::Rank).data().toInt(), 1);
    QCOMPARE(model.index(9, SearchResultsModel::Rank).data().toInt(), 10);
    QCOMPARE(model.index(0, SearchResultsModel::Name).data().toString(),
             QFileInfo(clip.path).completeBaseName());
    QCOMPARE(model.index(0, SearchResultsModel::Label).data().toString(), clip.label);
    QCOMPARE(model.index(0, SearchResultsModel::Cost).data(SortRole).toDouble(),
             results.front().cost);
    FrameNumbering::setBase(0);
    const QString span = u"%1–%2"_qs.arg(results.front().startFrame).arg(results.front().endFrame);
    QCOMPARE(model.index(0, SearchResultsModel::Span).data().toString(), span);
    QCOMPARE(results.front().startFrame, clip.keyframes[1]);
    QVERIFY(model.index(0, 0).data(SummaryRole).toString().startsWith(u"1. "_qs));
    const MotionBelt belt = model.index(0, 0).data(BeltRole).value<MotionBelt>();
    QCOMPARE(belt.spanStart, results.front().startFrame);
    QCOMPARE(belt.spanEnd, results.front().endFrame);
    QCOMPARE(model.index(0, 0).data(FrameRole).toInt(), results.front().startFrame);
    // Frames counted from 1 when the user wants them so; the data underneath is the same.
    FrameNumbering::setBase(1);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    model.refreshText();
    QCOMPARE(changed.count(), 1);
    QCOMPARE(model.index(0, SearchResultsModel::Span).data().toString(),
             u"%1–%2"_qs.arg(results.front().startFrame + 1).arg(results.front().endFrame + 1));
    QCOMPARE(model.index(0, 0).data(FrameRole).toInt(), results.front().startFrame);
    FrameNumbering::setBase(0);

    // Sorted by cost through the proxy: ascending is the rank order; by name, alphabetical.
    ClipFilterModel proxy;
    proxy.setSourceModel(&model);
    proxy.setFilterColumns(SearchResultsModel::Name, SearchResultsModel::Label);
    QAbstractItemModelTester proxyTester(&proxy,
                                         QAbstractItemModelTester::FailureReportingMode::QtTest);
    proxy.sort(SearchResultsModel::Cost, Qt::DescendingOrder);
    QCOMPARE(proxy.index(0, SearchResultsModel::Rank).data().toInt(), 10);
    proxy.sort(SearchResultsModel::Name, Qt::AscendingOrder);
    for (int r = 1; r < proxy.rowCount(); ++r)
        QVERIFY(proxy.index(r - 1, SearchResultsModel::Name).data().toString().toLower() <=
                proxy.index(r, SearchResultsModel::Name).data().toString().toLower());
    proxy.setFilterText(clip.label);
    QVERIFY(proxy.rowCount() >= 1 && proxy.rowCount() <= 10);

    // A change of database empties it; results of another database are not shown.
    QSignalSpy resets(&model, &QAbstractItemModel::modelReset);
    model.setResults(m_b, {SearchResult{m_a->motionCount() + 5, 1.0, 0, 1, {}}});
    QCOMPARE(resets.count(), 1);
    QCOMPARE(model.rowCount(), 0);
    model.setResults(m_a, results);
    model.clear();
    QCOMPARE(model.rowCount(), 0);
}

void TestModels::resultBeltsAreBuiltOnceOffTheUiThread()
{
    const std::vector<SearchResult> a = searchForClip(*m_a, m_a->motionCount() / 3);
    const std::vector<SearchResult> b = searchForClip(*m_b, m_b->motionCount() / 2);
    QCOMPARE(int(a.size()), 10);
    QVERIFY(!b.empty());
    SearchResultsModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    model.setResults(m_a, a);
    // Until the event loop turns, a row has its placeholder: the clip's length and the matched
    // span, no poses (the row keeps its height; the strip is drawn empty).
    const MotionBelt placeholder = model.index(0, 0).data(BeltRole).value<MotionBelt>();
    QVERIFY(placeholder.poses.empty() && placeholder.frames.empty());
    QCOMPARE(placeholder.frameCount, m_a->motion(a[0].motion).frames);
    QCOMPARE(placeholder.spanStart, a[0].startFrame);
    QCOMPARE(placeholder.spanEnd, a[0].endFrame);
    QTRY_VERIFY(beltsReady(model));
    // Each row said that its belt changed, and nothing else did.
    QVERIFY(!changed.isEmpty());
    std::vector<bool> told(a.size(), false);
    for (const QList<QVariant> &signal : changed) {
        QCOMPARE(signal.at(2).value<QList<int>>(), QList<int>{BeltRole});
        for (int row = signal.at(0).toModelIndex().row(); row <= signal.at(1).toModelIndex().row();
             ++row)
            told[size_t(row)] = true;
    }
    QVERIFY(std::all_of(told.begin(), told.end(), [](bool t) { return t; }));
    for (int row = 0; row < model.rowCount(); ++row) {
        const MotionBelt belt = model.index(row, 0).data(BeltRole).value<MotionBelt>();
        const QString difference = beltDifference(belt, beltOf(*m_a, a[size_t(row)]));
        QVERIFY2(difference.isEmpty(), qPrintable(u"row %1: "_qs.arg(row) + difference));
        QCOMPARE(belt.views.size(), belt.poses.size());
    }
    // Built once: asking again hands back the same belt, not a new one.
    QCOMPARE(model.index(2, 0).data(BeltRole).constData(),
             model.index(2, 0).data(BeltRole).constData());

    // Replaced while their belts are being built, a's results are never shown again: b's rows
    // get b's belts, from b's placeholders on.
    model.setResults(m_a, a);
    QVERIFY(!beltsReady(model));       // asks for every row's
    QCoreApplication::processEvents(); // the build starts
    model.setResults(m_b, b);
    changed.clear();
    QCOMPARE(model.rowCount(), int(b.size()));
    QCOMPARE(model.index(0, 0).data(BeltRole).value<MotionBelt>().frameCount,
             m_b->motion(b[0].motion).frames);
    QVERIFY(model.index(0, 0).data(BeltRole).value<MotionBelt>().poses.empty());
    QTRY_VERIFY(beltsReady(model));
    QTest::qWait(50); // anything a's cancelled build had left would have arrived by now
    for (int row = 0; row < model.rowCount(); ++row) {
        const MotionBelt belt = model.index(row, 0).data(BeltRole).value<MotionBelt>();
        const QString difference = beltDifference(belt, beltOf(*m_b, b[size_t(row)]));
        QVERIFY2(difference.isEmpty(), qPrintable(u"row %1: "_qs.arg(row) + difference));
    }
    for (const QList<QVariant> &signal : changed)
        QVERIFY(signal.at(1).toModelIndex().row() < int(b.size()));
    model.clear();
    QTest::qWait(20);
    QCOMPARE(model.rowCount(), 0);
}

void TestModels::modelsGoWhileTheirBeltsAreBuilt()
{
    // A model destroyed (or reset) while its belts are being built: the build stops, nothing
    // arrives at the model that is gone, and the database it held lives until the build ends.
    std::weak_ptr<const MotionDatabase> held;
    {
        auto database = std::make_shared<const MotionDatabase>(*m_a);
        held = database;
        auto library = std::make_unique<MotionLibraryModel>();
        library->setDatabase(database);
        auto results = std::make_unique<SearchResultsModel>();
        results->setResults(database, searchForClip(*database, database->motionCount() / 3));
        QVERIFY(results->rowCount() > 0);
        QVERIFY(!beltsReady(*library) && !beltsReady(*results));
        QCoreApplication::processEvents(); // the builds start
        database.reset();
        QVERIFY(!held.expired());
        library.reset();
        results.reset();
    }
    QTRY_VERIFY(held.expired());
    MotionLibraryModel library;
    for (int i = 0; i < 5; ++i) {
        library.setDatabase(i % 2 ? m_b : m_a);
        QVERIFY(!beltsReady(library));
        QCoreApplication::processEvents();
    }
    QTRY_VERIFY(beltsReady(library));
    QCOMPARE(library.database(), m_a.get());
    const int last = library.rowCount() - 1;
    const MotionBelt belt = library.index(last, 0).data(BeltRole).value<MotionBelt>();
    QVERIFY2(beltDifference(belt, MotionBelt::ofDatabaseMotion(*m_a, last)).isEmpty(),
             qPrintable(beltDifference(belt, MotionBelt::ofDatabaseMotion(*m_a, last))));
}

void TestModels::segmentsModelKeepsRowsAndResults()
{
    SegmentsModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 1); // one segment of everything
    QCOMPARE(model.index(0).data().toString(), u"Segment 1"_qs);
    QSignalSpy inserted(&model, &QAbstractItemModel::rowsInserted);
    QSignalSpy removed(&model, &QAbstractItemModel::rowsRemoved);
    QSignalSpy resets(&model, &QAbstractItemModel::modelReset);
    model.setSegments({{0, 1, 2}, {3, 4}});
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(inserted.count(), 1);
    QCOMPARE(model.index(0).data().toString(), u"Segment 1: keyframes 1–3"_qs);
    QCOMPARE(model.index(1).data().toString(), u"Segment 2: keyframes 4–5"_qs);
    QCOMPARE(model.index(1).data(KeyframesRole).toList(), (QVariantList{3, 4}));
    model.setResults(1, {SearchResult{0, 0.5, 0, 10, {}}, SearchResult{1, 0.7, 5, 20, {}}});
    QCOMPARE(model.index(1).data(ResultCountRole).toInt(), 2);
    QCOMPARE(model.index(0).data(ResultCountRole).toInt(), 0);
    // The first segment changes: the second keeps its results, nothing is reset.
    model.setSegments({{0, 1}, {3, 4}});
    QCOMPARE(model.index(0).data().toString(), u"Segment 1: keyframes 1–2"_qs);
    QCOMPARE(model.results(1).size(), size_t(2));
    model.setSegments({{0}});
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(removed.count(), 1);
    QCOMPARE(model.index(0).data().toString(), u"Segment 1: keyframe 1"_qs);
    QCOMPARE(resets.count(), 0);
    model.clearResults();
    QCOMPARE(model.index(0).data(ResultCountRole).toInt(), 0);
}

void TestModels::frameReferenceTravelsAsMime()
{
    MotionLibraryModel model;
    model.setDatabase(m_a);
    const QModelIndex index = model.index(7, MotionLibraryModel::Name);
    QVERIFY(model.mimeTypes().contains(FrameReference::mimeType()));
    std::unique_ptr<QMimeData> mime(model.mimeData({index}));
    QVERIFY(mime && mime->hasFormat(u"application/x-motionsketch-frame"_qs));
    const std::optional<FrameReference> frame = FrameReference::fromMimeData(mime.get());
    QVERIFY(frame);
    QCOMPARE(frame->database, m_a->folder());
    QCOMPARE(frame->motion, m_a->motion(7).path);
    QCOMPARE(frame->take, 0);
    QCOMPARE(frame->frame, model.defaultFrame(7));
    QVERIFY(QFileInfo::exists(frame->filePath()));
    QMimeData text;
    text.setText(u"not a frame"_qs);
    QVERIFY(!FrameReference::fromMimeData(&text));
}

// A dropped frame is drawn from its best view, its joints placed where the pose projects, and
// its strokes read back as the same figure; a frame between key poses comes from the file.
void TestModels::poseBecomesAnEditableKeyframe()
{
    const DatabaseMotion &clip = m_a->motion(3);
    const int key = clip.keyframes[clip.keyframes.size() / 2];
    const Result<StickPose> fromDatabase =
        PoseKeyframe::poseOf({m_a->folder(), clip.path, 0, key}, m_a.get());
    QVERIFY2(fromDatabase, qPrintable(fromDatabase.error()));
    const Result<StickPose> fromFile = PoseKeyframe::poseOf({m_a->folder(), clip.path, 0, key});
    QVERIFY2(fromFile, qPrintable(fromFile.error()));
    // The database keeps poses as floats: the file's pose agrees to that precision.
    for (int j = 0; j < kStickJointCount; ++j)
        QVERIFY((*fromDatabase)[size_t(j)].isApprox((*fromFile)[size_t(j)], 1e-4) ||
                ((*fromDatabase)[size_t(j)] - (*fromFile)[size_t(j)]).norm() < 1e-4);
    const Result<StickPose> between = PoseKeyframe::poseOf({m_a->folder(), clip.path, 0, key + 1});
    QVERIFY(between);
    QVERIFY(
        ((*between)[toIndex(StickJoint::LeftWrist)] - (*fromFile)[toIndex(StickJoint::LeftWrist)])
            .norm() < 0.2);
    QVERIFY(!PoseKeyframe::poseOf({m_a->folder(), clip.path, 0, clip.frames + 10}));
    QVERIFY(!PoseKeyframe::poseOf({m_a->folder(), u"missing.bvh"_qs, 0, 0}));

    const SketchKeyframe keyframe = PoseKeyframe::fromPose(*fromDatabase, QSizeF(400, 400));
    QVERIFY(keyframe.joints);
    QCOMPARE(keyframe.strokes.size(), size_t(6));
    for (const Eigen::Vector2d &p : *keyframe.joints)
        QVERIFY(p.x() >= 0 && p.x() <= 400 && p.y() >= 0 && p.y() <= 400);
    QVERIFY(sketchFigureHeight(*keyframe.joints) > 150);
    const Result<RecognizedFigure> read = SketchRecognizer::recognize(keyframe.strokes);
    QVERIFY2(read, qPrintable(read.error()));
    const double height = sketchFigureHeight(*keyframe.joints);
    for (StickJoint j : {StickJoint::Head, StickJoint::Neck, StickJoint::Pelvis})
        QVERIFY2((read->joints[toIndex(j)] - (*keyframe.joints)[toIndex(j)]).norm() < 0.1 * height,
                 qPrintable(stickJointName(j)));
}

QTEST_GUILESS_MAIN(TestModels)
#include "test_models.moc"
