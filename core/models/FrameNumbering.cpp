#include "models/FrameNumbering.h"

#include <atomic>

namespace ms {

namespace {

// Read from worker threads too (tooltips, thumbnails), written only by the settings.
std::atomic<int> g_base = 0;

} // namespace

int FrameNumbering::base()
{
    return g_base.load(std::memory_order_relaxed);
}

void FrameNumbering::setBase(int base)
{
    g_base.store(base == 1 ? 1 : 0, std::memory_order_relaxed);
}

} // namespace ms
