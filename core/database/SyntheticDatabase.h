#pragma once

#include "database/MotionDatabase.h"

namespace ms {

// A database of motions with random poses (normalised features uniform in the usual range,
// ten keyframes half a second apart per motion), for benchmarks and load tests at sizes no
// real library on this machine has. Random poses are the hard case for a search: no motion is
// much nearer to a query than another, so lower bounds prune least.
MotionDatabase syntheticDatabase(int keyframes, quint32 seed = 7);

} // namespace ms
