add_executable(motionsketch
    gui/main.cpp
    gui/MainWindow.h gui/MainWindow.cpp
    gui/TransportBar.h gui/TransportBar.cpp
    gui/SketchSearch.h gui/SketchSearch.cpp
)
target_link_libraries(motionsketch PRIVATE motionsketch_widgets motionsketch_warnings)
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
    cli/ComposeCommand.cpp
)
target_link_libraries(motionsketch-cli PRIVATE motionsketch_core motionsketch_warnings)
target_compile_definitions(motionsketch-cli PRIVATE MOTIONSKETCH_VERSION="${PROJECT_VERSION}")

install(TARGETS motionsketch motionsketch-cli RUNTIME DESTINATION bin)
target_include_directories(motionsketch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(motionsketch-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
