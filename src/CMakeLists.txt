# One static library per group of modules (DESIGN.md layout). Sources are globbed so that a new
# file in a module directory joins its library without editing this file.
function(hmadem_library name)
  cmake_parse_arguments(L "" "" "DIRS;DEPENDS" ${ARGN})
  set(srcs)
  foreach(dir IN LISTS L_DIRS)
    file(GLOB dir_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hmadem/${dir}/*.cpp)
    list(APPEND srcs ${dir_srcs})
  endforeach()
  if(srcs)
    add_library(hmadem_${name} STATIC ${srcs})
    target_link_libraries(hmadem_${name} PUBLIC hmadem_options ${L_DEPENDS})
  else()
    add_library(hmadem_${name} INTERFACE)
    target_link_libraries(hmadem_${name} INTERFACE hmadem_options ${L_DEPENDS})
  endif()
endfunction()

# Pure libraries (no engine): they only share core/ headers such as error.hpp.
hmadem_library(rheology DIRS rheology DEPENDS Ceres::ceres)
hmadem_library(mix DIRS mix DEPENDS tomlplusplus::tomlplusplus)
hmadem_library(analysis DIRS analysis DEPENDS hmadem_mix Boost::headers)
# The DEM engine: scene, walls, broad phase, contact laws, integration, wall drivers.
hmadem_library(engine DIRS core engine geometry neighbor contact motion control DEPENDS hmadem_rheology)
# Files: scenario reader, CSV/JSON/VTK writers, checkpoints, progress.
hmadem_library(io DIRS io DEPENDS hmadem_engine hmadem_mix hmadem_analysis tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
# Protocols and studies tie everything together.
hmadem_library(protocol DIRS protocol study
               DEPENDS hmadem_engine hmadem_io hmadem_mix hmadem_analysis hmadem_rheology)

# Reports: one HTML page of a run, study, voids or fit folder (`hmadem report`).
hmadem_library(report DIRS report DEPENDS hmadem_protocol)

# Studies across machines (`mpirun hmadem study`) when Open MPI is installed (libopenmpi-dev);
# without it a study runs on one machine.
# Only the C API is used (from C++): the deprecated C++ bindings are skipped.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(hmadem_protocol PUBLIC MPI::MPI_CXX)
  target_compile_definitions(hmadem_protocol PUBLIC HMADEM_HAVE_MPI=1)
endif()
