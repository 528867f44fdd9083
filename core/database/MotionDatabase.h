#pragma once

#include "Result.h"
#include "analysis/JointPaths.h"
#include "analysis/PoseFeatures.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace ms {

// One indexed motion: where it is and where its keyframes sit in the feature matrix.
struct DatabaseMotion
{
    QString path; // relative to the database folder
    int take = 0;
    QString name;
    QString label;
    int frames = 0;
    double fps = 0;
    QString skeletonSignature;
    std::vector<int> keyframes; // frame numbers
    int firstKeyframe = 0;      // row of keyframes[0] in the feature matrix
};

// Where one motion's keyframes sit, in a compact array the search streams through instead of
// the DatabaseMotion records (a few cache lines each, strings and all).
struct KeyframeSpan
{
    int first = 0; // row in the feature matrix
    int count = 0;
    double fps = 0;
};

// An indexed folder of motions, loaded for searching: every keyframe's normalised features in
// one contiguous row-major matrix (keyframeCount() x kFeatureCount floats), which is what an
// exhaustive search streams through. Several databases can be open at once.
class MotionDatabase
{
public:
    // Opens the catalog that MotionIndexer built for folder (at catalogPathFor(folder) unless
    // given). An incomplete catalog (an index run that was stopped) opens with what it holds.
    // A read-only library's shipped catalog is not looked at: ShippedCatalog::refreshCache()
    // brings it to the cache, where opening a library decides to.
    static Result<MotionDatabase> open(const QString &folder, const QString &catalogPath = {});

    // A database held only in memory (synthetic data for benchmarks and tests): motions with
    // their keyframes, and kFeatureCount normalised floats per keyframe in motion order.
    static MotionDatabase fromMemory(std::vector<DatabaseMotion> motions,
                                     std::vector<float> features,
                                     const FeatureNormalizer &normalizer);

    // Where folder's catalog is: next to the data (folder/.motionsketch/catalog.sqlite) when
    // the folder is writable, else (a read-only share, a system folder such as the installed
    // demo library) in the user's cache folder, named after the folder's absolute path. Only
    // looks: nothing is made or written.
    static QString catalogPathFor(const QString &folder);
    // Makes the folder a catalog at `catalogPath` goes in, for an index run about to write it.
    static Status ensureCatalogFolder(const QString &catalogPath);

    const QString &folder() const { return m_folder; }
    bool isComplete() const { return m_complete; }
    int motionCount() const { return int(m_motions.size()); }
    int keyframeCount() const { return int(m_features.size() / kFeatureCount); }
    const DatabaseMotion &motion(int index) const { return m_motions[index]; }
    const std::vector<DatabaseMotion> &motions() const { return m_motions; }
    const float *features() const { return m_features.data(); }
    const float *keyframeFeatures(int row) const
    {
        return m_features.data() + size_t(row) * kFeatureCount;
    }
    const KeyframeSpan &keyframeSpan(int motion) const { return m_spans[motion]; }
    // The frame numbers of every keyframe, in matrix order (motion(i).keyframes, contiguous).
    const int *keyframeFrames(int row) const { return m_frames.data() + row; }
    // Body-frame stick poses of the keyframes (what sketches are lifted against); databases
    // made fromMemory have none.
    bool hasPoses() const { return !m_poses.empty(); }
    StickPose keyframePose(int row) const;
    // The body's heading at the keyframe (MotionSummary::headings); 0 without poses.
    double keyframeHeading(int row) const
    {
        return size_t(row) < m_headings.size() ? double(m_headings[size_t(row)]) : 0.0;
    }
    // The keyframe's pose in the body frame of another keyframe of its motion: turned by the
    // heading between them, as one camera in the scene saw both.
    StickPose keyframePose(int row, int referenceRow) const;
    // Where the trail joints of a motion go (JointPaths); empty for databases made fromMemory.
    const JointPaths &jointPaths(int motion) const { return m_paths[size_t(motion)]; }
    int motionOfKeyframe(int row) const;
    const FeatureNormalizer &normalizer() const { return m_normalizer; }
    int indexOf(const QString &path, int take = 0) const;
    // Whether a file (relative to the folder) is one the database holds motions of, any take.
    bool holdsFile(const QString &path) const;

private:
    QString m_folder;
    bool m_complete = false;
    std::vector<DatabaseMotion> m_motions;
    // Fills the search's compact copies of the motions' keyframe spans and frame numbers.
    void indexKeyframes();

    std::vector<float> m_features;
    std::vector<KeyframeSpan> m_spans;
    std::vector<int> m_frames;
    std::vector<float> m_poses; // kStickJointCount x 3 per keyframe
    std::vector<float> m_headings;
    std::vector<JointPaths> m_paths; // one per motion
    FeatureNormalizer m_normalizer;
};

} // namespace ms
