# Widgets draw core's models and turn gestures into core calls.
add_library(motionsketch_widgets STATIC
    SkeletonView.h SkeletonView.cpp
    SketchCanvas.h SketchCanvas.cpp
    StoryboardPanel.h StoryboardPanel.cpp
    KeyframeTimeline.h KeyframeTimeline.cpp
    MotionBeltDelegate.h MotionBeltDelegate.cpp
    MotionBeltPainter.h MotionBeltPainter.cpp
    MotionBeltWidget.h MotionBeltWidget.cpp
    SketchCommands.h SketchCommands.cpp
    ClipListView.h ClipListView.cpp
    DatabaseBrowser.h DatabaseBrowser.cpp
)
target_include_directories(motionsketch_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motionsketch_widgets PUBLIC motionsketch_core Qt6::Widgets PRIVATE motionsketch_warnings)
