find_package(Catch2 REQUIRED)
include(Catch)

# One test executable per library, sources mirroring the tree.
file(GLOB_RECURSE SQUAMA_ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp)
add_executable(squama_engine_tests test_main.cpp test_paths.cpp ${SQUAMA_ENGINE_TESTS})
target_link_libraries(squama_engine_tests PRIVATE squama_engine Catch2::Catch2 squama_warnings)
target_compile_definitions(squama_engine_tests PRIVATE
  SQUAMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SQUAMA_BINARY="$<TARGET_FILE:squama>")
target_include_directories(squama_engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(squama_engine_tests)

file(GLOB SQUAMA_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(squama_app_tests test_main.cpp test_paths.cpp ${SQUAMA_APP_TESTS})
target_link_libraries(squama_app_tests PRIVATE squama_engine squama_gui Catch2::Catch2 squama_warnings)
target_compile_definitions(squama_app_tests PRIVATE
  SQUAMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SQUAMA_BINARY="$<TARGET_FILE:squama>")
target_include_directories(squama_app_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(squama_app_tests squama)
catch_discover_tests(squama_app_tests)

file(GLOB_RECURSE SQUAMA_FABRICATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fabrication/*.cpp)
add_executable(squama_fabrication_tests test_main.cpp test_paths.cpp ${SQUAMA_FABRICATION_TESTS})
target_link_libraries(squama_fabrication_tests PRIVATE squama_fabrication Catch2::Catch2 squama_warnings)
target_compile_definitions(squama_fabrication_tests PRIVATE
  SQUAMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SQUAMA_BINARY="$<TARGET_FILE:squama>")
target_include_directories(squama_fabrication_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(squama_fabrication_tests squama)
catch_discover_tests(squama_fabrication_tests)
