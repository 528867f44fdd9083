#pragma once

#include "gui/RecentList.h"

namespace ms {

// The project files (.msproj) opened or saved last, newest first: File ▸ Open Recent Project.
struct RecentProjects
{
    static constexpr int kMax = 8;
    static RecentList paths() { return {QStringLiteral("project/recent"), kMax}; }
};

} // namespace ms
