cmake_minimum_required(VERSION 3.25)
project(yalta_studio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# CI (which sets CI=true) builds with -Werror; a developer's build only warns.
if(DEFINED ENV{CI} AND "$ENV{CI}")
    set(yalta_werror_default ON)
else()
    set(yalta_werror_default OFF)
endif()
option(YALTA_WERROR "Treat compiler warnings as errors" ${yalta_werror_default})
option(YALTA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(YALTA_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(YALTA_CORE_ONLY "Build only the core, the yalta CLI and their tests (no Qt)" OFF)
option(YALTA_BENCHMARKS "Build the Google Benchmark programs" ON)

# Warnings, shared by every target of the project.
add_library(yalta_warnings INTERFACE)
add_library(yalta::warnings ALIAS yalta_warnings)
target_compile_options(yalta_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${YALTA_WERROR}>:-Werror>)

if(YALTA_FUZZ)
    set(YALTA_SANITIZE ON)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(YALTA_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(GTest REQUIRED)
if(YALTA_BENCHMARKS)
    find_package(benchmark REQUIRED)
endif()
if(NOT YALTA_CORE_ONLY)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Svg Test WebSockets)
    qt_standard_project_setup()
endif()

enable_testing()
include(GoogleTest)

include(cmake/yalta_part.cmake)
add_subdirectory(core)
if(NOT YALTA_CORE_ONLY)
    add_subdirectory(robot)
    add_subdirectory(editor)
    add_subdirectory(monitor)
    add_subdirectory(simulation)
endif()
add_subdirectory(app)
add_subdirectory(packaging) # install rules and the Debian packages
add_subdirectory(tests)
