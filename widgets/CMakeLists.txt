# Widgets draw core's models and turn gestures into core calls.
add_library(motionsketch_widgets STATIC
    SkeletonView.h SkeletonView.cpp
    StrokesItem.h StrokesItem.cpp
    TrailsItem.h TrailsItem.cpp
    TrailPainter.h TrailPainter.cpp
    StickFigureOverlay.h StickFigureOverlay.cpp
    SketchCanvas.h SketchCanvas.cpp
    StoryboardPanel.h StoryboardPanel.cpp
    FloorPlanView.h FloorPlanView.cpp
    KeyframeTimeline.h KeyframeTimeline.cpp
    MotionBeltDelegate.h MotionBeltDelegate.cpp
    MotionBeltPainter.h MotionBeltPainter.cpp
    MotionBeltLayout.h MotionBeltLayout.cpp
    MotionBeltThumbnails.h MotionBeltThumbnails.cpp
    MotionBeltTimelinePainter.h MotionBeltTimelinePainter.cpp
    MotionBeltWidget.h MotionBeltWidget.cpp
    StoryboardCommands.h StoryboardCommands.cpp
    GraphCommands.h GraphCommands.cpp
    TranslatedCommand.h TranslatedCommand.cpp
    NodeItem.h NodeItem.cpp
    EdgeItem.h EdgeItem.cpp
    NodeEditorScene.h NodeEditorScene.cpp
    NodeEditor.h NodeEditor.cpp
    NodeInspector.h NodeInspector.cpp
    NodeEditorPanel.h NodeEditorPanel.cpp
    TimelineTrack.h TimelineTrack.cpp
    OutputTimeline.h OutputTimeline.cpp
    ClipListView.h ClipListView.cpp
    DatabaseBrowser.h DatabaseBrowser.cpp
)
target_include_directories(motionsketch_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motionsketch_widgets PUBLIC motionsketch_core Qt6::Widgets PRIVATE motionsketch_warnings)

# The OpenGL 3D viewport; SkeletonViewFactory falls back to the QPainter SkeletonView where no
# GL context can be had.
find_package(Qt6 REQUIRED COMPONENTS OpenGL OpenGLWidgets)
target_sources(motionsketch_widgets PRIVATE
    SkeletonViewport.h SketchComparison.h BodySides.h BodySides.cpp SidePalette.h SidePalette.cpp MotionBounds.h MotionBounds.cpp
    OrbitCamera.h OrbitCamera.cpp LimbMeshes.h LimbMeshes.cpp
    SkeletonFigure.h SkeletonFigure.cpp GlSkeletonShaders.h GlSkeletonShaders.cpp
    GlSkeletonRenderer.h GlSkeletonRenderer.cpp GlSkeletonView.h GlSkeletonView.cpp
    SketchPoseView.h SketchPoseView.cpp GlSkeletonViewport.h GlSkeletonViewport.cpp
    SkeletonViewFactory.h SkeletonViewFactory.cpp)
target_link_libraries(motionsketch_widgets PUBLIC Qt6::OpenGL Qt6::OpenGLWidgets)
