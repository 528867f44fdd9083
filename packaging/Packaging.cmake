# Installation and packages (DESIGN.md, "Layout": packaging/). Included from the top-level
# CMakeLists.txt after the targets exist.
#   cmake --build build --target package    -> build/motionsketch_<version>_<arch>.deb and
#                                             build/motionsketch-<version>-Linux-<cpu>.tar.gz
#   scripts/package.sh                      -> the same, then validated and tried out
# On Windows the same target makes an NSIS installer, on macOS a DragNDrop disk image.
include(GNUInstallDirs)

# One application id everywhere: desktop entry, icon name, AppStream id, MIME package.
set(MOTIONSKETCH_APP_ID io.github.motionsketch.motionsketch)
# Placeholder home of the project; also written in the metainfo's <url> and <screenshot>.
set(MOTIONSKETCH_HOMEPAGE https://github.com/motionsketch/MotionSketch)
set(MOTIONSKETCH_LINUX_DIR ${PROJECT_SOURCE_DIR}/resources/linux)

# The executables' own install rule is in app/CMakeLists.txt (bin/). On Windows and macOS Qt's
# libraries and plugins go beside them (windeployqt / macdeployqt).
if(WIN32 OR APPLE)
    qt_generate_deploy_app_script(TARGET motionsketch
        FILENAME_VARIABLE motionsketch_deploy_script NO_UNSUPPORTED_PLATFORM_ERROR)
    install(SCRIPT ${motionsketch_deploy_script})
endif()

install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/motionsketch)
# The README's links lead into docs/: kept beside it, pictures and all.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/motionsketch/docs)
# Debian's place for the licence is doc/<package>/copyright; elsewhere it is LICENSE.
if(UNIX AND NOT APPLE)
    install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/motionsketch
        RENAME copyright)
else()
    install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION .)
endif()

# Hooks for parts that other work adds, installed when they exist at install time (OPTIONAL),
# so that a build without them still packages.
#  - The demo motion library (issue 8, item 3) is made at build time and installed by
#    app/CMakeLists.txt (MOTIONSKETCH_DEMO_DIR -> share/motionsketch/demo-library);
#    scripts/package.sh checks that it is in the package and searches it from there.
#  - Translations (issue 8, item 1) are meant to be compiled into the executables as Qt
#    resources; .qm files that should also lie beside them go into MOTIONSKETCH_QM_DIR and
#    are installed as share/motionsketch/translations. Qt's own (qtbase_ja) come from
#    Debian's qt6-translations-l10n, which the .deb recommends.
set(MOTIONSKETCH_QM_DIR ${PROJECT_BINARY_DIR}/translations-qm CACHE PATH
    "Folder of compiled translations (.qm) to install as share/motionsketch/translations")
install(DIRECTORY ${MOTIONSKETCH_QM_DIR}/
    DESTINATION ${CMAKE_INSTALL_DATADIR}/motionsketch/translations OPTIONAL
    FILES_MATCHING PATTERN "*.qm")

# Debian's package documentation: the changelog (a native package's is doc/<package>/
# changelog.gz, in Debian's own format) and a manual page for each program, made by help2man
# from the program's own --help and --version so that the two cannot drift apart.
if(UNIX AND NOT APPLE)
    set(changelog ${PROJECT_SOURCE_DIR}/packaging/changelog)
    file(STRINGS ${changelog} newest LIMIT_COUNT 1)
    if(NOT newest MATCHES "^motionsketch \\(${PROJECT_VERSION}\\) ")
        message(FATAL_ERROR "packaging/changelog starts with \"${newest}\": its first entry "
            "must be for this version, ${PROJECT_VERSION}. Add one (dch -v ${PROJECT_VERSION}).")
    endif()
    find_program(MOTIONSKETCH_GZIP gzip REQUIRED)
    find_program(MOTIONSKETCH_HELP2MAN help2man)
    if(NOT MOTIONSKETCH_HELP2MAN)
        message(FATAL_ERROR "MotionSketch makes its manual pages with help2man (Debian package "
            "help2man, which scripts/setup.sh installs). Install it and configure again.")
    endif()
    set(doc_dir ${CMAKE_CURRENT_BINARY_DIR}/package-doc)
    add_custom_command(OUTPUT ${doc_dir}/changelog.gz
        COMMAND ${CMAKE_COMMAND} -E make_directory ${doc_dir}
        COMMAND ${CMAKE_COMMAND} -E copy ${changelog} ${doc_dir}/changelog
        COMMAND ${MOTIONSKETCH_GZIP} -9nf ${doc_dir}/changelog
        DEPENDS ${changelog}
        VERBATIM)
    set(manual_pages)
    set(motionsketch_summary "find and combine motion-capture clips by sketching stick figures")
    set(motionsketch-cli_summary "index, search and compose motion-capture libraries by sketch")
    foreach(program motionsketch motionsketch-cli)
        set(page ${doc_dir}/${program}.1)
        # In English, whatever the machine's or the builder's own settings say, and without a
        # display.
        add_custom_command(OUTPUT ${page}.gz
            COMMAND ${CMAKE_COMMAND} -E make_directory ${doc_dir}/config
            COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen LC_ALL=C.UTF-8 LANGUAGE=
                XDG_CONFIG_HOME=${doc_dir}/config
                ${MOTIONSKETCH_HELP2MAN} --no-info --section=1 --name=${${program}_summary}
                --version-string=${PROJECT_VERSION}
                --output=${page} $<TARGET_FILE:${program}>
            COMMAND ${MOTIONSKETCH_GZIP} -9nf ${page}
            DEPENDS ${program}
            COMMENT "Writing the manual page of ${program} from its --help"
            VERBATIM)
        list(APPEND manual_pages ${page}.gz)
    endforeach()
    add_custom_target(motionsketch_package_doc ALL DEPENDS ${doc_dir}/changelog.gz ${manual_pages})
    install(FILES ${doc_dir}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/motionsketch)
    install(FILES ${manual_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# Desktop integration for Linux and other freedesktop systems.
if(UNIX AND NOT APPLE)
    set(icon_svg ${MOTIONSKETCH_LINUX_DIR}/${MOTIONSKETCH_APP_ID}.svg)
    set(icon_sizes 16 32 48 64 128 256)

    # The PNG sizes are rendered from the SVG at build time.
    find_program(MOTIONSKETCH_RSVG_CONVERT rsvg-convert)
    find_program(MOTIONSKETCH_IM_CONVERT NAMES magick convert)
    if(NOT MOTIONSKETCH_RSVG_CONVERT AND NOT MOTIONSKETCH_IM_CONVERT)
        message(FATAL_ERROR
            "MotionSketch renders its PNG icons from ${icon_svg} at build time and needs "
            "rsvg-convert (Debian package librsvg2-bin, which scripts/setup.sh installs) or "
            "ImageMagick's convert. Install one of them and configure again.")
    endif()
    set(icon_pngs)
    foreach(size IN LISTS icon_sizes)
        set(dir ${CMAKE_CURRENT_BINARY_DIR}/icons/hicolor/${size}x${size}/apps)
        set(png ${dir}/${MOTIONSKETCH_APP_ID}.png)
        if(MOTIONSKETCH_RSVG_CONVERT)
            set(render ${MOTIONSKETCH_RSVG_CONVERT} --width=${size} --height=${size}
                --keep-aspect-ratio --output=${png} ${icon_svg})
        else()
            math(EXPR density "72 * ${size} / 64 + 1")
            set(render ${MOTIONSKETCH_IM_CONVERT} -background none -density ${density}
                ${icon_svg} -resize ${size}x${size} ${png})
        endif()
        add_custom_command(OUTPUT ${png}
            COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
            COMMAND ${render}
            DEPENDS ${icon_svg}
            COMMENT "Rendering the ${size} px application icon"
            VERBATIM)
        list(APPEND icon_pngs ${png})
        install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
    endforeach()
    add_custom_target(motionsketch_icons ALL DEPENDS ${icon_pngs})

    install(FILES ${icon_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
    install(FILES ${MOTIONSKETCH_LINUX_DIR}/${MOTIONSKETCH_APP_ID}.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES ${MOTIONSKETCH_LINUX_DIR}/${MOTIONSKETCH_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
    # Debian's triggers (shared-mime-info, desktop-file-utils, the icon cache) update the
    # system databases from these folders; no maintainer scripts are needed.
    install(FILES ${MOTIONSKETCH_LINUX_DIR}/${MOTIONSKETCH_APP_ID}.mime.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME ${MOTIONSKETCH_APP_ID}.xml)
endif()

# CPack
set(CPACK_VERBATIM_VARIABLES ON)
set(CPACK_PACKAGE_NAME motionsketch)
set(CPACK_PACKAGE_VENDOR "The MotionSketch developers")
set(CPACK_PACKAGE_CONTACT "MotionSketch developers <motionsketch@users.noreply.github.com>")
set(CPACK_PACKAGE_HOMEPAGE_URL ${MOTIONSKETCH_HOMEPAGE})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Find and combine motion-capture clips by sketching stick figures")
# Lines of at most 80 characters: the Debian control file shows them as they are.
set(CPACK_PACKAGE_DESCRIPTION [[
MotionSketch is a tool for animators. Draw a few stick-figure keyframes and it
finds the clips in a motion-capture library whose poses and timing match the
sketch, shows them as Motion Belts (the key poses along each clip's timeline)
and exports motions as BVH, FBX or glTF. It reads BVH, ASF/AMC, FBX, glTF and
Collada files.

The package also contains motionsketch-cli, the command-line tool for indexing
motion libraries, searching them by sketch or by example, and converting.]])
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE) # shown by the installers
set(CPACK_PACKAGE_INSTALL_DIRECTORY MotionSketch)
set(CPACK_PACKAGE_EXECUTABLES motionsketch MotionSketch)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_FILE_NAME ${CPACK_PACKAGE_NAME}-${PROJECT_VERSION}-${CMAKE_SYSTEM_NAME}-${CMAKE_SYSTEM_PROCESSOR})
if(WIN32)
    set(CPACK_GENERATOR NSIS ZIP)
elseif(APPLE)
    set(CPACK_GENERATOR DragNDrop TGZ)
else()
    set(CPACK_GENERATOR DEB TGZ)
endif()
set(CPACK_SOURCE_GENERATOR TXZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\.git/" "/build[^/]*/" "\\.user$")

# Debian
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
# Linked libraries come from dpkg-shlibdeps; plugins loaded at run time are named here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, qt6-wayland")

# Windows (NSIS): Start menu entry, optional PATH entry for the CLI, .msproj association.
set(CPACK_NSIS_PACKAGE_NAME MotionSketch)
set(CPACK_NSIS_DISPLAY_NAME "MotionSketch ${PROJECT_VERSION}")
set(CPACK_NSIS_URL_INFO_ABOUT ${MOTIONSKETCH_HOMEPAGE})
set(CPACK_NSIS_CONTACT ${CPACK_PACKAGE_CONTACT})
set(CPACK_NSIS_INSTALLED_ICON_NAME "bin\\motionsketch.exe")
set(CPACK_NSIS_ENABLE_UNINSTALL_BEFORE_INSTALL ON)
set(CPACK_NSIS_MODIFY_PATH ON)
set(CPACK_NSIS_EXTRA_INSTALL_COMMANDS [[
WriteRegStr HKCR '.msproj' '' 'MotionSketch.Project'
WriteRegStr HKCR 'MotionSketch.Project' '' 'MotionSketch project'
WriteRegStr HKCR 'MotionSketch.Project\DefaultIcon' '' '$INSTDIR\bin\motionsketch.exe,0'
WriteRegStr HKCR 'MotionSketch.Project\shell\open\command' '' '"$INSTDIR\bin\motionsketch.exe" "%1"'
]])
set(CPACK_NSIS_EXTRA_UNINSTALL_COMMANDS [[
DeleteRegKey HKCR '.msproj'
DeleteRegKey HKCR 'MotionSketch.Project'
]])

# macOS (DragNDrop): the app bundle on a compressed disk image.
set(CPACK_DMG_VOLUME_NAME "MotionSketch ${PROJECT_VERSION}")
set(CPACK_DMG_FORMAT UDZO)

include(CPack)

# CTest: the package built and checked as scripts/package.sh does (label "packaging"), so
# that .ci/run checks the .deb. It skips (exit 77) when a packaging tool is missing. Not in the
# sanitizer build: a package of instrumented binaries says nothing about the real one.
if(MOTIONSKETCH_BUILD_TESTS AND UNIX AND NOT APPLE AND NOT MOTIONSKETCH_SANITIZE)
    add_test(NAME package_check
        COMMAND ${PROJECT_SOURCE_DIR}/scripts/package.sh --build-dir ${PROJECT_BINARY_DIR})
    set_tests_properties(package_check PROPERTIES
        LABELS packaging TIMEOUT 1800 SKIP_RETURN_CODE 77 RUN_SERIAL ON)
endif()
