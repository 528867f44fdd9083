# The window: a library of its own, which the app's main() and the window's tests link.
add_library(motionsketch_gui STATIC
    gui/MainWindow.h gui/MainWindow.cpp
    gui/ClipViewer.h gui/ClipViewer.cpp
    gui/DockLayout.h gui/DockLayout.cpp
    gui/StoryboardController.h gui/StoryboardController.cpp
    gui/DatabaseController.h gui/DatabaseController.cpp
    gui/ResultsPanel.h gui/ResultsPanel.cpp
    gui/TransportBar.h gui/TransportBar.cpp
    gui/SketchSearch.h gui/SketchSearch.cpp
    gui/AppSettings.h gui/AppSettings.cpp
    gui/RecentDatabases.h gui/RecentDatabases.cpp
    gui/SettingsDialog.h gui/SettingsDialog.cpp
    gui/ShortcutsDialog.h gui/ShortcutsDialog.cpp
    gui/CompositionDocks.h gui/CompositionDocks.cpp
    gui/CompositionController.h gui/CompositionController.cpp
    gui/ProjectController.h gui/ProjectController.cpp
    gui/DatabaseLabels.h gui/DatabaseLabels.cpp
    gui/RecentList.h gui/RecentList.cpp gui/RecentProjects.h
    gui/ResultComparison.h gui/ResultComparison.cpp
    gui/SegmentChoiceModel.h gui/SegmentChoiceModel.cpp
    gui/FolderIndexing.h gui/FolderIndexing.cpp
    gui/ExportDialog.h gui/ExportDialog.cpp
    gui/JointMappingDialog.h gui/JointMappingDialog.cpp
)
target_link_libraries(motionsketch_gui PUBLIC motionsketch_widgets PRIVATE motionsketch_warnings)
target_include_directories(motionsketch_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The sample sketch is a resource of the executable: a static library's resources would need
# Q_INIT_RESOURCE to survive linking.
add_executable(motionsketch gui/main.cpp ${PROJECT_SOURCE_DIR}/resources/samples.qrc)
target_link_libraries(motionsketch PRIVATE motionsketch_gui motionsketch_warnings)
target_compile_definitions(motionsketch PRIVATE MOTIONSKETCH_VERSION="${PROJECT_VERSION}")

add_executable(motionsketch-cli
    cli/main.cpp
    cli/Cli.h cli/Cli.cpp
    cli/InfoCommand.cpp
    cli/ConvertCommand.cpp
    cli/IndexCommand.cpp
    cli/SearchCommand.cpp
    cli/RecognizeCommand.cpp
    cli/SketchInput.h cli/SketchInput.cpp
    cli/DeliveryOptions.h cli/DeliveryOptions.cpp
    cli/ComposeCommand.cpp
    cli/ExportCommand.cpp
    cli/DemoCommand.cpp
)
target_link_libraries(motionsketch-cli PRIVATE motionsketch_core motionsketch_warnings)
target_compile_definitions(motionsketch-cli PRIVATE MOTIONSKETCH_VERSION="${PROJECT_VERSION}")

include(${PROJECT_SOURCE_DIR}/translations/Translations.cmake)

install(TARGETS motionsketch motionsketch-cli RUNTIME DESTINATION bin)

# The demo library is made by the project's own code at build time (nothing fetched is
# shipped): build/demo-library, installed as share/motionsketch/demo-library, which is where
# the app looks for it beside its executable.
set(MOTIONSKETCH_DEMO_DIR ${CMAKE_BINARY_DIR}/demo-library CACHE INTERNAL "the demo library")
add_custom_command(OUTPUT ${MOTIONSKETCH_DEMO_DIR}/walk_normal.bvh
    COMMAND motionsketch-cli demo-library ${MOTIONSKETCH_DEMO_DIR}
    DEPENDS motionsketch-cli
    COMMENT "Making the demo motion library")
add_custom_target(demo_library ALL DEPENDS ${MOTIONSKETCH_DEMO_DIR}/walk_normal.bvh)
# Opening the demo from the build folder (the tests, scripts/run.sh) indexes it into
# demo-library/.motionsketch/. FILES_MATCHING leaves the catalog out but still makes its folder,
# empty, in the package; an installed library is read-only and keeps its catalog in the cache.
install(DIRECTORY ${MOTIONSKETCH_DEMO_DIR}/ DESTINATION share/motionsketch/demo-library
    FILES_MATCHING PATTERN "*.bvh" PATTERN "*.json" PATTERN ".motionsketch" EXCLUDE)
target_include_directories(motionsketch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(motionsketch-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
