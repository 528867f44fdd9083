# Qt Test executables, one per area, registered with CTest. Tests that need the real motion
# data find it through MOTIONSKETCH_DATA (scripts/test.sh unpacks ../shared/data there) and
# skip with a message when it is absent.
add_library(motionsketch_testsupport STATIC support/TestData.h support/TestData.cpp
    support/TestPoses.h support/TestPoses.cpp)
target_include_directories(motionsketch_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(motionsketch_testsupport PUBLIC motionsketch_core Qt6::Test PRIVATE motionsketch_warnings)

function(motionsketch_test name)
    cmake_parse_arguments(T "WIDGETS" "TIMEOUT" "LIBS;ENV" ${ARGN})
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE motionsketch_testsupport motionsketch_warnings ${T_LIBS})
    if(T_WIDGETS)
        target_link_libraries(${name} PRIVATE motionsketch_widgets)
    endif()
    target_compile_definitions(${name} PRIVATE
        MOTIONSKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIONSKETCH_CLI_PATH="$<TARGET_FILE:motionsketch-cli>")
    add_test(NAME ${name} COMMAND ${name})
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 600)
    endif()
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT}
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANGUAGE=en;${T_ENV}")
endfunction()

motionsketch_test(test_motion)
motionsketch_test(test_latestonly)
motionsketch_test(test_humanoid)
motionsketch_test(test_bvh)
motionsketch_test(test_asfamc)
motionsketch_test(test_assimp_import)
motionsketch_test(test_export LIBS assimp::assimp)
motionsketch_test(test_delivery)
motionsketch_test(test_blender_interop TIMEOUT 1200)
motionsketch_test(test_cli)
motionsketch_test(test_mainwindow WIDGETS)
target_sources(test_mainwindow PRIVATE ${PROJECT_SOURCE_DIR}/resources/samples.qrc)
target_link_libraries(test_mainwindow PRIVATE motionsketch_gui)
# The kill-and-restore test starts the app itself.
target_compile_definitions(test_mainwindow PRIVATE MOTIONSKETCH_GUI_PATH="$<TARGET_FILE:motionsketch>")
add_dependencies(test_mainwindow motionsketch)
# The window's shell (labels of a database, recent projects, the browser's hover preview, the
# viewport's side by side).
motionsketch_test(test_appshell WIDGETS)
target_sources(test_appshell PRIVATE ${PROJECT_SOURCE_DIR}/resources/samples.qrc)
target_link_libraries(test_appshell PRIVATE motionsketch_gui)
# Where its screenshot of the window over the Bandai data goes (build/screenshots).
target_compile_definitions(test_appshell PRIVATE MOTIONSKETCH_BINARY_DIR="${CMAKE_BINARY_DIR}")
# Side by side needs the OpenGL viewport: on an X display (Xvfb) as test_glview.
add_test(NAME test_appshell_gl COMMAND test_appshell sideBySideComparesTheMatchedPose)
set_tests_properties(test_appshell_gl PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
add_dependencies(test_cli motionsketch-cli)
add_dependencies(test_blender_interop motionsketch-cli)
motionsketch_test(test_features)
motionsketch_test(test_keyframes)
motionsketch_test(test_database)
add_dependencies(test_database motionsketch-cli)
motionsketch_test(test_matcher)
motionsketch_test(test_route)
motionsketch_test(test_trails)
motionsketch_test(test_search)
add_dependencies(test_search motionsketch-cli)
motionsketch_test(test_sketchfile)
motionsketch_test(test_synthesizer)
motionsketch_test(test_recognizer)
motionsketch_test(test_figurefit)
motionsketch_test(test_lifter)
motionsketch_test(test_hostile)
add_dependencies(test_hostile motionsketch-cli)
motionsketch_test(test_sketchcanvas WIDGETS)
motionsketch_test(test_motionbelt WIDGETS)
motionsketch_test(test_nodeeditor WIDGETS)
motionsketch_test(test_outputtimeline WIDGETS)
motionsketch_test(test_compose)
motionsketch_test(test_posewarp)
motionsketch_test(test_demo)
motionsketch_test(test_searchload)
motionsketch_test(test_storyboard WIDGETS)
motionsketch_test(test_floorplan WIDGETS)
motionsketch_test(test_models)
motionsketch_test(test_graph)
motionsketch_test(test_graphevaluator)
motionsketch_test(test_autocompose WIDGETS)
add_dependencies(test_autocompose motionsketch-cli)
motionsketch_test(test_project)
target_sources(test_project PRIVATE support/ProjectSamples.h support/ProjectSamples.cpp
    support/JsonMutation.h)
add_dependencies(test_project motionsketch-cli)
# The kill test's child: autosaves a project in a loop until test_recovery SIGKILLs it.
add_executable(autosave_child support/autosave_child.cpp support/ProjectSamples.h
    support/ProjectSamples.cpp)
target_include_directories(autosave_child PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(autosave_child PRIVATE motionsketch_core motionsketch_warnings)
target_compile_definitions(autosave_child PRIVATE MOTIONSKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motionsketch_test(test_recovery)
target_sources(test_recovery PRIVATE support/ProjectSamples.h support/ProjectSamples.cpp)
target_compile_definitions(test_recovery PRIVATE AUTOSAVE_CHILD_PATH="$<TARGET_FILE:autosave_child>")
add_dependencies(test_recovery autosave_child)
# The OpenGL viewport needs a real display (scripts/test.sh starts Xvfb and passes DISPLAY);
# without one it skips. The second run checks the QPainter fallback on the offscreen platform.
motionsketch_test(test_glview WIDGETS ENV QT_QPA_PLATFORM=xcb)
add_test(NAME test_glview_offscreen COMMAND test_glview factoryChoosesByPlatform)
set_tests_properties(test_glview_offscreen PROPERTIES TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# Every source string has a finished Japanese translation (and English its plural forms);
# scripts/check-translations.sh names the missing ones and how to add them.
add_test(NAME translations_complete COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-translations.sh
    $<TARGET_FILE:Qt6::lupdate> ${MOTIONSKETCH_LUPDATE_PROJECT}
    ${_Qt6_LINGUIST_TOOLS_DIR}/GenerateLUpdateProject.cmake ${PROJECT_SOURCE_DIR}/translations)
set_tests_properties(translations_complete PROPERTIES TIMEOUT 60
    ENVIRONMENT "CMAKE=${CMAKE_COMMAND}")
# The window's language switch is tested on the translations the app embeds.
qt_add_resources(test_mainwindow test_mainwindow_translations PREFIX /i18n
    BASE ${CMAKE_BINARY_DIR}/app FILES ${MOTIONSKETCH_QM_FILES})
add_dependencies(test_mainwindow motionsketch_lrelease)
# Japanese wrapped between phrases, in the translations the app embeds.
motionsketch_test(test_phrasebreaks LIBS Qt6::Gui)
qt_add_resources(test_phrasebreaks test_phrasebreaks_translations PREFIX /i18n
    BASE ${CMAKE_BINARY_DIR}/app FILES ${MOTIONSKETCH_QM_FILES})
add_dependencies(test_phrasebreaks motionsketch_lrelease)
# The screenshot shows the window as the app starts it: English with its plural forms.
qt_add_resources(test_appshell test_appshell_translations PREFIX /i18n
    BASE ${CMAKE_BINARY_DIR}/app FILES ${MOTIONSKETCH_QM_FILES})
add_dependencies(test_appshell motionsketch_lrelease)
