file(GLOB_RECURSE SQUAMA_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(squama_engine STATIC ${SQUAMA_ENGINE_SOURCES})
target_include_directories(squama_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(squama_engine
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
         SimTKsimbody SimTKmath SimTKcommon
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::NLOPT_CXX squama_warnings)
target_compile_definitions(squama_engine PUBLIC SQUAMA_VERSION="${PROJECT_VERSION}")
target_compile_definitions(squama_engine PRIVATE SQUAMA_DEFAULT_DATA_DIR="${SQUAMA_DATA_DIR}")
