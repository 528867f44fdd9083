#pragma once

#include <QString>

class QWidget;

namespace ms {

class SkeletonViewport;

// The 3D view for this display: the OpenGL viewport (GlSkeletonViewport) when an OpenGL 3.3
// core context can be made here, else the QPainter SkeletonView (the offscreen platform of
// the tests, remote desktops without GL, broken drivers). Says which and why in the log, and
// in *why when given. MOTIONSKETCH_NO_GL=1 asks for the QPainter view.
SkeletonViewport *createSkeletonView(QWidget *parent, QString *why = nullptr);

// Whether the OpenGL viewport can run here; *why says why not, or names the renderer. The
// answer is worked out once per process.
bool glViewportAvailable(QString *why = nullptr);

} // namespace ms
