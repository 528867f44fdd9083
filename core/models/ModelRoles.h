#pragma once

#include <Qt>

namespace ms {

// The roles MotionSketch's item models offer beyond Qt's, shared by the models in core and
// the views in widgets so that one delegate and one drag code serve every clip list.
enum ModelRole : int {
    BeltRole = Qt::UserRole, // MotionBelt: drawn under the row's text by MotionBeltDelegate
    SummaryRole,             // QString: the row as a list shows it, two lines
    SortRole,                // the column's value for sorting: numbers as numbers
    MotionIndexRole,         // int: the clip's index in its MotionDatabase
    PathRole,                // QString: the clip's path relative to the database folder
    TakeRole,                // int: the take in a file of several
    FolderRole,              // QString: the database folder
    FrameRole,               // int: the frame "use this pose" takes when no other is pointed at
    KeyframesRole,           // QVariantList of int: a segment's sketch keyframes
    ResultCountRole,         // int: how many clips a segment's search found
};

} // namespace ms
