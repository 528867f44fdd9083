cmake_minimum_required(VERSION 3.21)
# A build in the source tree would mix generated files with the project's own (and has been
# committed by mistake before): build beside it, as the README says.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
    message(FATAL_ERROR "MotionSketch is built outside its source folder: "
                        "cmake -S . -B build (then remove CMakeCache.txt and CMakeFiles/ here)")
endif()
project(MotionSketch VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Sketch-based motion retrieval and generation for animators")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MOTIONSKETCH_BUILD_TESTS "Build the Qt Test suite" ON)
option(MOTIONSKETCH_BUILD_BENCHMARKS "Build the benchmark executables" ON)
option(MOTIONSKETCH_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(MOTIONSKETCH_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Concurrent Sql Gui Widgets Test)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# Warnings are errors-in-waiting: keep the build clean.
add_library(motionsketch_warnings INTERFACE)
target_compile_options(motionsketch_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Woverloaded-virtual>)
target_compile_definitions(motionsketch_warnings INTERFACE
    QT_NO_CAST_FROM_ASCII QT_NO_URL_CAST_FROM_STRING QT_DISABLE_DEPRECATED_UP_TO=0x060400)

if(MOTIONSKETCH_SANITIZE OR MOTIONSKETCH_FUZZ)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
if(MOTIONSKETCH_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)  # install folders for app/ and packaging/
add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)
include(packaging/Packaging.cmake)

if(MOTIONSKETCH_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(MOTIONSKETCH_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
if(MOTIONSKETCH_FUZZ)
    add_subdirectory(fuzz)
endif()
