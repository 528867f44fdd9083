// Project file JSON -> Project -> JSON again, which must read back the same; and the same
// bytes as a recovery file's project.

#include "FuzzSupport.h"
#include "project/ProjectFile.h"
#include "sketch/SketchFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ensureApplication();
    const QByteArray json(reinterpret_cast<const char *>(data), qsizetype(size));
    // Relative database paths resolve against the project's folder, which need not exist.
    const QString projectPath = QStringLiteral("/nonexistent/fuzz/project.msproj");
    const ms::Result<ms::OpenedProject> opened =
        ms::ProjectFile::parse(json, projectPath, QStringLiteral("fuzz.msproj"));
    if (!opened)
        return 0;
    const ms::Project &project = opened->project;
    const QByteArray again = ms::ProjectFile::toJson(project, projectPath);
    const ms::Result<ms::OpenedProject> back = ms::ProjectFile::parse(again, projectPath);
    // What we write we must read back: the same sketch, choices, graph, database and UI state.
    if (!back || back->project.segments() != project.segments() ||
        ms::SketchFile::toJson(back->project.sketch()) !=
            ms::SketchFile::toJson(project.sketch()) ||
        back->project.graph().nodes().size() != project.graph().nodes().size() ||
        back->project.graph().edges() != project.graph().edges() ||
        back->project.databaseFolder() != project.databaseFolder() ||
        back->project.catalogPath() != project.catalogPath() ||
        back->project.currentSegment() != project.currentSegment() ||
        back->project.playheadFrame() != project.playheadFrame())
        __builtin_trap();
    if (ms::ProjectFile::toJson(back->project, projectPath) != again)
        __builtin_trap();
    return 0;
}
