# The interface's translations (included from app/CMakeLists.txt, where the two executables
# are made). translations/motionsketch_ja.ts holds every string in Japanese; motionsketch_en.ts
# only the English plural forms ("%n clip(s)" → "1 clip", "2 clips"), the source strings being
# English. Both are compiled by lrelease into .qm files embedded in the GUI and the CLI under
# :/i18n (core/i18n/Translations loads them).
#
#   cmake --build build --target update_translations   # after adding or changing a tr() string
#
# runs lupdate over every source of app/, widgets/ and core/ (the glob picks up new files) and
# merges new strings into both .ts files; translate the new entries of motionsketch_ja.ts (Qt
# Linguist, or by hand: fill <translation> and drop type="unfinished"). The CTest test
# translations_complete fails while a string has no finished Japanese translation.
#
# Qt 6.4's qt_add_translations() makes one lupdate per target; the GUI and the CLI share these
# .ts files, so lupdate runs once over both sources (motionsketch_lupdate for Japanese,
# motionsketch-cli_lupdate for the English plurals, both under update_translations) and the
# .qm files made once are added to both executables.
find_package(Qt6 ${Qt6_VERSION} REQUIRED COMPONENTS LinguistTools)

file(GLOB_RECURSE MOTIONSKETCH_I18N_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.h
    ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h
    ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h)
set(MOTIONSKETCH_I18N_INCLUDES
    ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/widgets ${PROJECT_SOURCE_DIR}/core)
set(MOTIONSKETCH_TS_JA ${PROJECT_SOURCE_DIR}/translations/motionsketch_ja.ts)
set(MOTIONSKETCH_TS_EN ${PROJECT_SOURCE_DIR}/translations/motionsketch_en.ts)
# No source locations: with several people editing the sources, line numbers in the .ts would
# change in every update; the contexts and the strings are what a translator works from.
# Strings no longer in the sources are kept (type="vanished"), not dropped: an update run in a
# tree without someone's unfinished work would otherwise throw its translations away. The
# check (translations_complete) fails while the committed files keep any: carry them over
# (scripts/carry-translations.py), then lupdate -no-obsolete on the .ts files clears them out.
set(MOTIONSKETCH_LUPDATE_OPTIONS -locations none -silent)

qt_add_lupdate(motionsketch
    TS_FILES ${MOTIONSKETCH_TS_JA}
    SOURCES ${MOTIONSKETCH_I18N_SOURCES}
    INCLUDE_DIRECTORIES ${MOTIONSKETCH_I18N_INCLUDES}
    OPTIONS ${MOTIONSKETCH_LUPDATE_OPTIONS})
qt_add_lupdate(motionsketch-cli
    TS_FILES ${MOTIONSKETCH_TS_EN}
    SOURCES ${MOTIONSKETCH_I18N_SOURCES}
    INCLUDE_DIRECTORIES ${MOTIONSKETCH_I18N_INCLUDES}
    OPTIONS ${MOTIONSKETCH_LUPDATE_OPTIONS} -pluralonly)
qt_add_lrelease(motionsketch
    TS_FILES ${MOTIONSKETCH_TS_JA} ${MOTIONSKETCH_TS_EN}
    OPTIONS -silent
    QM_FILES_OUTPUT_VARIABLE MOTIONSKETCH_QM_FILES)
foreach(target motionsketch motionsketch-cli)
    qt_add_resources(${target} ${target}_translations
        PREFIX /i18n
        BASE ${CMAKE_CURRENT_BINARY_DIR}
        FILES ${MOTIONSKETCH_QM_FILES})
endforeach()
add_dependencies(motionsketch-cli motionsketch_lrelease)
# For tests that switch languages (test_mainwindow).
set(MOTIONSKETCH_QM_FILES ${MOTIONSKETCH_QM_FILES} CACHE INTERNAL "the compiled translations")

# The lupdate project of the Japanese file, read by the completeness check.
set(MOTIONSKETCH_LUPDATE_PROJECT ${CMAKE_CURRENT_BINARY_DIR}/.lupdate/motionsketch_project.cmake
    CACHE INTERNAL "lupdate's project description of the sources")
