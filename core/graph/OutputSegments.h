#pragma once

#include "graph/MotionGraph.h"

#include <QString>

#include <optional>
#include <vector>

namespace ms {

// The graph parameter that an edge on the output timeline stands for: dragging the edge by
// some output frames sets the parameter to trimmedValue(). Speed nodes on the way scale the
// drag (one output frame is `scale` frames of the node's own input).
struct TrimTarget
{
    int node = -1; // -1: nothing in the graph moves this edge
    QString parameter;
    int index = -1; // the element of a list parameter (a Concatenate's "blends"), or -1
    int value = 0;  // the current value, with "to the last frame" (-1) resolved to a frame
    double scale = 1;
    int sign = 1; // +1: the value grows as the edge moves right
    int minimum = 0;
    int maximum = 1 << 30;
    bool valid() const { return node >= 0; }
};

// One clip as it plays in the output: output frames [start, end), blends included.
struct OutputSegment
{
    int start = 0, end = 0;
    int clipNode = -1; // the Clip node that plays here
    TrimTarget in, out;
    int warpNode = -1; // the Warp that retimes it and bends its poses, if any
};

// A cross-fade in the output: frames [start, start + length).
struct OutputBlend
{
    int start = 0, length = 0;
    TrimTarget frames;
};

struct OutputSegments
{
    int frames = 0;
    std::vector<OutputSegment> segments; // by start
    std::vector<OutputBlend> blends;     // by start
};

// Where the clips of node id's output play and which parameters trim them (issue 7, part 4):
// the same walk as NodeEvaluator's marks, keeping for every clip edge the innermost node that
// sets it (a Clip's in/out, or the Cut that cuts into the clip) and for every blend the node
// that sets its length (a Blend's frames, a Concatenate's blends[i]). From the graph's last
// evaluation, which must be current (MotionGraph::outdatedNodes); nullopt when the node did
// not evaluate.
std::optional<OutputSegments> outputSegments(const MotionGraph &graph, int id);
std::optional<OutputSegments> outputSegments(const MotionGraph &graph); // of the Output node

// The parameter value after its edge moved by `frames` output frames, within its bounds.
int trimmedValue(const TrimTarget &target, double frames);

} // namespace ms
