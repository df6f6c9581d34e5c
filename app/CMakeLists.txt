# The GUI and offscreen rendering: Dear ImGui (Debian's static libimgui with
# its GLFW and OpenGL2 backends), GLFW + libGL for the window, OSMesa loaded
# at run time for offscreen images (app/gui/osmesa_gl.h says why), stb for
# PNG, giflib for GIF. Only app/ links these.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(GIF REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)

file(GLOB SQUAMA_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
add_library(squama_gui STATIC ${SQUAMA_GUI_SOURCES})
target_include_directories(squama_gui PUBLIC ${STB_INCLUDE_DIR} ${OSMESA_INCLUDE_DIR})
target_link_libraries(squama_gui
  PUBLIC squama_engine squama_fabrication PkgConfig::IMGUI PkgConfig::GLFW OpenGL::GL GIF::GIF ${STB_LIBRARY} ${CMAKE_DL_LIBS}
  PRIVATE squama_warnings)

file(GLOB SQUAMA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(squama ${SQUAMA_APP_SOURCES})
set_target_properties(squama PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(squama PRIVATE squama_engine squama_fabrication squama_gui CLI11::CLI11 squama_warnings)
target_compile_definitions(squama PRIVATE SQUAMA_DATA_DIR="${SQUAMA_DATA_DIR}")

# Open MPI (optional: libopenmpi-dev, installed by scripts/setup): `squama
# train` spreads its environments over the ranks of mpirun / srun. Without it
# the binary is single-process.
# The C API from C++ (MPI_CXX_SKIP_MPICXX: not the removed C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_compile_definitions(squama PRIVATE SQUAMA_HAVE_MPI)
  target_link_libraries(squama PRIVATE MPI::MPI_CXX)
endif()
set(SQUAMA_HAVE_MPI ${MPI_CXX_FOUND} PARENT_SCOPE)
