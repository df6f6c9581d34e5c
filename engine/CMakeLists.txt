# Four layers, each a static library:
#   squama_core    data model, file readers, friction, reports (no Simbody)
#   squama_kernel  the planar kernel (engine/sim/kernel/: no Simbody, NDEBUG)
#   squama_sim     everything that includes Simbody headers (engine/sim/)
#   squama_engine  tasks, learning, design, deployment: built on both
file(GLOB_RECURSE SQUAMA_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(SQUAMA_CORE_DIRS util io model scale parsing friction report contact)
set(SQUAMA_CORE_SOURCES "")
foreach(dir ${SQUAMA_CORE_DIRS})
  file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  list(APPEND SQUAMA_CORE_SOURCES ${found})
endforeach()
file(GLOB SQUAMA_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
file(GLOB SQUAMA_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/kernel/*.cpp)
set(SQUAMA_ENGINE_SOURCES ${SQUAMA_ALL_SOURCES})
list(REMOVE_ITEM SQUAMA_ENGINE_SOURCES ${SQUAMA_CORE_SOURCES} ${SQUAMA_SIM_SOURCES} ${SQUAMA_KERNEL_SOURCES})

# The planar kernel (engine/sim/kernel/): no Simbody header, so it is built
# with NDEBUG and with its own floating-point rules: no FMA contraction and no
# fast-math, so a step gives the same bits on every machine and build.
add_library(squama_kernel STATIC ${SQUAMA_KERNEL_SOURCES})
target_link_libraries(squama_kernel PUBLIC squama_core PRIVATE squama_warnings)
target_compile_definitions(squama_kernel PRIVATE NDEBUG)
target_compile_options(squama_kernel PRIVATE -O2 -ffp-contract=off -fno-fast-math)

add_library(squama_core STATIC ${SQUAMA_CORE_SOURCES})
target_include_directories(squama_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(squama_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus box2d::box2d squama_warnings)
target_compile_definitions(squama_core PUBLIC SQUAMA_VERSION="${PROJECT_VERSION}")
target_compile_definitions(squama_core PRIVATE SQUAMA_DEFAULT_DATA_DIR="${SQUAMA_DATA_DIR}")

# C++17: Simbody 3.7's headers are ambiguous under C++20's rewritten comparison
# operators. Assertions stay on (root CMakeLists.txt, sim/simbody_guard.h).
add_library(squama_sim STATIC ${SQUAMA_SIM_SOURCES})
set_target_properties(squama_sim PROPERTIES CXX_STANDARD 17)
target_link_libraries(squama_sim
  PUBLIC squama_kernel squama_core
  PRIVATE SimTKsimbody SimTKmath SimTKcommon squama_warnings)
# GCC 12 flags Simbody's inline small-vector code (-Warray-bounds false positive).
target_compile_options(squama_sim PRIVATE -Wno-array-bounds)

# run.py is a real Python file (engine/deploy/run.py); its text is embedded
# into the engine at build time (a change to it re-runs this step).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/deploy/run.py SQUAMA_RUN_PY)
string(FIND "${SQUAMA_RUN_PY}" ")squama_run_py" SQUAMA_RUN_PY_CLASH)
if(NOT SQUAMA_RUN_PY_CLASH EQUAL -1)
  message(FATAL_ERROR "engine/deploy/run.py contains the raw-string delimiter )squama_run_py")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/deploy/run.py)
configure_file(deploy/run_py_source.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/run_py_source.cpp @ONLY)
list(APPEND SQUAMA_ENGINE_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/run_py_source.cpp)

add_library(squama_engine STATIC ${SQUAMA_ENGINE_SOURCES})
target_link_libraries(squama_engine
  PUBLIC squama_sim squama_core
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::NLOPT_CXX squama_warnings)
