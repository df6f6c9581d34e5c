cmake_minimum_required(VERSION 3.25)
project(squama VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Debian's Simbody is built with assertions on and its headers change class
# layout without them, so Release here keeps assertions (remove NDEBUG from the
# default Release flags). engine/sim/simbody_guard.h fails the build otherwise.
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags (assertions kept)" FORCE)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g" CACHE STRING "RelWithDebInfo flags (assertions kept)" FORCE)

# Before any find_package: CGAL's config declares BUILD_TESTING OFF otherwise.
include(CTest)

option(SQUAMA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SQUAMA_WERROR "Treat warnings as errors" ON)

add_library(squama_warnings INTERFACE)
target_compile_options(squama_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(SQUAMA_WERROR)
  target_compile_options(squama_warnings INTERFACE -Werror)
endif()
if(SQUAMA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Simbody REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(box2d REQUIRED)  # collision manifolds only (engine/contact/collide.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT_CXX REQUIRED IMPORTED_TARGET nlopt_cxx)

# Where the shipped scale library, meshes and projects live (used as defaults
# by the executable and by tests; overridable at run time with SQUAMA_DATA_DIR).
set(SQUAMA_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(engine)
add_subdirectory(fabrication)
add_subdirectory(app)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
