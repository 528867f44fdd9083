#pragma once

#include "Result.h"
#include "compose/Character.h"
#include "compose/DrawnPose.h"
#include "compose/TransitionCost.h"
#include "compose/TransitionQuality.h"
#include "graph/MotionGraph.h"
#include "search/SearchEngine.h"
#include "sketch/Sketch.h"

#include <QJsonObject>

#include <memory>
#include <vector>

namespace ms {

class MotionDatabase;

struct AutoComposeOptions
{
    int top = 5;                 // candidates per segment, from the top of its results
    double transitionWeight = 1; // λ: transition cost against search cost
    // Each matched span is widened by this much on both sides (where the clip has frames) so
    // that blends fade through material around the span rather than eating into it.
    double marginSeconds = 0.5;
    // ...and then each end by up to this much more, to where the body moves least about its
    // root, so that a segment plays a whole step or gesture rather than a cut through one
    // (0: the widened span as it is). On the sketch's timing only the composition's own start
    // and end reach out: between segments the sketch says how long each plays.
    double wholeActionSeconds = 1.0;
    // Bounds of a junction's blend; within them the shortest that looks continuous.
    double shortestBlendSeconds = 0.2;
    double longestBlendSeconds = 1.0;
    // The rig every clip is put on before it is cut and blended; without one, the skeleton of
    // the first segment's best result (clips of other skeletons are retargeted onto it).
    std::shared_ptr<const Character> character;
    // The sketch's keyframe times per segment, in seconds (Sketch::segmentTimes): each clip
    // then goes through a Warp node that plays its matched poses at those times (bounded to
    // half to twice its own speed), the first keyframe where its clip has it. Empty: no Warp.
    std::vector<std::vector<double>> keyTimes;
    // Whether the Warps follow those times, or only mark where the poses play.
    bool followTiming = true;
    // The sketch's keyframes as drawn, per segment and query keyframe (KeyframeReading::
    // drawnPose), and how far each Warp bends its clip's poses towards them (0..1). With
    // keyTimes only; empty: the clips' own poses.
    std::vector<std::vector<DrawnPose>> drawings;
    double followDrawing = 1;
    // The sketch keyframe (from 0) of each query keyframe, per segment: a Warp keeps them, so
    // that a keyframe drawn again after Generate bends its clip anew (CompositionDocks).
    std::vector<std::vector<int>> sketchKeyframes;
    // The route drawn on the floor (Sketch::path): a Route node before the Output makes the
    // motion travel it, each pinned keyframe's pose at its point (keyframes as sketchKeyframes
    // count them). Empty: the motion goes where its clips go.
    FloorPath route;
};

// The clip chosen for one segment.
struct SegmentChoice
{
    int candidate = 0; // index in the segment's results (rank - 1)
    SearchResult result;
    QString path; // relative to the database folder, as the Clip node has it
    int take = 0;
    QString label;
    int first = 0, last = 0; // the frames of the source the clip plays: the widened span
    int clipNode = 0;
    int warpNode = 0; // 0: none
    // Where each matched keyframe's pose plays in the output: (query keyframe, output frame).
    std::vector<std::pair<int, int>> keyFrames;
};

// How two consecutive segments were joined.
struct JunctionChoice
{
    int blendFrames = 0;
    bool continuous = false; // a blend within the bounds keeps every step within ownStep
    TransitionCost cost;     // at the cut points, before blending
    // Measured on the composed motion from the last frame before the blend to the first after.
    TransitionQuality quality;
    // The larger of the two clips' own largest frame-to-frame step, as they play (retimed and
    // bent towards the drawings by their Warps).
    double ownStep = 0;
    double hardCutJump = 0; // the largest step the same junction has as a hard cut
};

struct Composition
{
    // Clips (each through its Warp) -> Concatenate (with two or more segments) -> Route (with
    // a route) -> Output
    MotionGraph graph;
    int routeNode = 0; // 0: none
    std::vector<SegmentChoice> segments;
    std::vector<JunctionChoice> junctions;
    double searchCost = 0;                        // summed over the chosen candidates
    double transitionCost = 0;                    // summed TransitionCost::total(), before λ
    std::shared_ptr<const ComposedMotion> motion; // the graph's output
    // What the graph plays the clips on: the options' character, else the skeleton of the first
    // segment's chosen clip.
    std::shared_ptr<const Character> character;
    QJsonObject toJson() const;
};

// Automatic composition (issue 7, part 5): one candidate per segment from each segment's top
// results, minimising Σ search cost + λ Σ transition cost by dynamic programming over the
// segments (Viterbi: the best path to each candidate of a segment only depends on the best
// paths to the previous segment's), then the graph that plays them: each clip cut to its
// widened matched span, consecutive clips blended over the shortest continuous blend in the
// bounds. Candidates are read through `loader` with their database paths and the choices made
// on one skeleton, the first segment's best clip's (clips of others are retargeted onto it),
// so that a sketch gives the same edit whatever the character; the graph's loader puts the
// clips on the options' character, else on the first segment's chosen clip's skeleton. Two
// consecutive segments do not play overlapping matched frames of one clip unless nothing else can
// follow; a segment with no usable candidate is an error that names it.
class AutoComposer
{
public:
    static Result<Composition> compose(const MotionDatabase &database,
                                       const std::vector<std::vector<SearchResult>> &candidates,
                                       ClipLoader loader, const AutoComposeOptions &options = {});
};

} // namespace ms
