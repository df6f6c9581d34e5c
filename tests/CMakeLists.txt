find_package(Catch2 REQUIRED)
include(Catch)

# One test executable per library, sources mirroring the tree (tests/<dir>/).
# Tests may run the built `squama` (SQUAMA_BINARY) and read the source tree.
function(squama_test_executable name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_executable(${name} test_main.cpp test_paths.cpp ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} Catch2::Catch2 squama_warnings)
  target_compile_definitions(${name} PRIVATE
    SQUAMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SQUAMA_BINARY="$<TARGET_FILE:squama>")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(SQUAMA_SANITIZE)
    # GCC 12 misreports std::regex internals (used by Catch2) as uninitialized
    # under sanitizer instrumentation.
    target_compile_options(${name} PRIVATE -Wno-maybe-uninitialized)
  endif()
  add_dependencies(${name} squama)
  if(SQUAMA_SANITIZE)
    # Leaks inside the system's GL stack (OSMesa/Mesa, GLFW, X11) are not ours.
    catch_discover_tests(${name} PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1")
  else()
    catch_discover_tests(${name})
  endif()
endfunction()

squama_test_executable(squama_engine_tests engine squama_engine tomlplusplus::tomlplusplus)  # toml++: io/toml_table_test
squama_test_executable(squama_app_tests app squama_engine squama_gui)
if(SQUAMA_HAVE_MPI)  # app/CMakeLists.txt: tests/app/mpi_cli_test.cpp runs mpirun
  target_compile_definitions(squama_app_tests PRIVATE SQUAMA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
squama_test_executable(squama_fabrication_tests fabrication squama_fabrication PkgConfig::MINIZIP)

# Layers only point down (a script over the sources; it checks itself first).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "layers: no include points up the tree (engine below app and fabrication, util/model/friction/io/scale/contact/parsing/sim/task/learn/problem/design in order)"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
set(study_archive_test "study archive: a batch's finished runs, saved into the repository and restored on a fresh machine, resume as finished with the same summary (scripts/study_archive)")
add_test(NAME ${study_archive_test}
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_archive_test.sh $<TARGET_FILE:squama> ${PROJECT_SOURCE_DIR})
if(SQUAMA_SANITIZE)  # the binary it runs draws curves.png through OSMesa: the same suppressions
  set_tests_properties(${study_archive_test}
                       PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()
add_test(NAME "run.py: the deployment runner byte-compiles (engine/deploy/run.py)"
         COMMAND Python3::Interpreter -c "import sys; compile(open(sys.argv[1]).read(), sys.argv[1], 'exec')"
                 ${PROJECT_SOURCE_DIR}/engine/deploy/run.py)

# Seeded mutation fuzzing of every input kind (tests/fuzz_inputs.py): exit 0
# or 2, never 1, a signal or a time-out, and every exit 2 names the file.
# Thousands of cases: -DSQUAMA_FUZZ_CASES=10000, or run the script directly.
set(SQUAMA_FUZZ_CASES 200 CACHE STRING "Cases of the fuzz test in the suite")
add_test(NAME "fuzz: mutated projects, designs, policies, checkpoints and scale CSVs exit 0 or 2 with a located message"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_inputs.py --squama $<TARGET_FILE:squama>
                 --source ${PROJECT_SOURCE_DIR} --cases ${SQUAMA_FUZZ_CASES} --seed 1 --timeout 120)
set_tests_properties("fuzz: mutated projects, designs, policies, checkpoints and scale CSVs exit 0 or 2 with a located message"
                     PROPERTIES TIMEOUT 1800)

# Independent check of fabricate's files (admesh for the STLs, Python's zip
# and XML readers for the 3MF packages) on every project and 3 random designs.
add_test(NAME "fabrication outputs: admesh finds every STL closed with normals that agree with the winding, and every 3MF parses with named objects on the bed"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_fabrication_outputs.py
                 --squama $<TARGET_FILE:squama> --source ${PROJECT_SOURCE_DIR})
