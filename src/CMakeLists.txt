# One static library per folder of src/hmadem (DESIGN.md layout), each linking only the folders
# it builds on. Sources are globbed so that a new file in a folder joins its library without
# editing this file. The folders a library names here, and the folders those build on, are the
# only ones its files may #include: cmake/check_layering.cmake checks that on every build (target
# hmadem_layering) and as the test layering.includes, because a static library by itself does not
# fail on an include of a header it does not link.
set(HMADEM_FOLDERS)
function(hmadem_library folder)
  cmake_parse_arguments(L "" "" "USES;DEPENDS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hmadem/${folder}/*.cpp)
  set(uses)
  foreach(used IN LISTS L_USES)
    list(APPEND uses hmadem_${used})
  endforeach()
  if(srcs)
    add_library(hmadem_${folder} STATIC ${srcs})
    target_link_libraries(hmadem_${folder} PUBLIC hmadem_options ${uses} ${L_DEPENDS})
    add_dependencies(hmadem_${folder} hmadem_layering)
  else()
    add_library(hmadem_${folder} INTERFACE)
    target_link_libraries(hmadem_${folder} INTERFACE hmadem_options ${uses} ${L_DEPENDS})
  endif()
  set(HMADEM_USES_${folder} ${L_USES} PARENT_SCOPE)
  set(HMADEM_FOLDERS ${HMADEM_FOLDERS} ${folder} PARENT_SCOPE)
endfunction()

add_custom_target(hmadem_layering DEPENDS ${PROJECT_BINARY_DIR}/layering.stamp)

# The ground floor: vectors and quaternions, units, errors, parallel helpers, particles, bodies.
hmadem_library(core)
# The one validation layer of every TOML input (scenarios, mix files, study plans): typed getters
# with ranges, unknown keys with suggestions, line numbers, --set overrides.
hmadem_library(input USES core DEPENDS tomlplusplus::tomlplusplus)
# Pure libraries (no engine): they use core (and analysis the mix ratios of mix/) only.
hmadem_library(rheology USES core DEPENDS Ceres::ceres)
hmadem_library(mix USES core input)
hmadem_library(analysis USES mix DEPENDS Boost::headers)
# The engine's folders, bottom up: walls; broad phase (pairs and wall candidates); contact laws;
# integration and the time step (which reads the laws' stiffness).
hmadem_library(geometry USES core)
hmadem_library(neighbor USES geometry)
hmadem_library(contact USES geometry neighbor rheology)
hmadem_library(motion USES contact)
# The Scene and Simulation::step, the DEM cycle, above the folders it runs.
hmadem_library(engine USES contact motion neighbor geometry)
# Wall drivers: plug-ins the engine calls through Simulation::WallDriver (a function of a Scene).
hmadem_library(control USES engine mix)
# Files: CSV/JSON/VTK writers, progress, the run folder (RunOutput records a
# Simulation).
hmadem_library(io USES engine rheology mix analysis input DEPENDS nlohmann_json::nlohmann_json)
# The virtual specimen's scene from a scenario: mold, particles (sizes from the mix, shapes,
# placement), contact laws with the mastic film, engine settings.
hmadem_library(specimen USES contact engine geometry io mix motion neighbor)
# Protocols tie the engine, the drivers, the files, the mix and the specimen's scene together.
hmadem_library(protocol USES specimen control engine io mix analysis)
# The two-particle verification of the Burgers and coated-stone laws through the engine's step
# against their closed forms (`hmadem verify-contact`).
hmadem_library(verification USES engine contact rheology)
# Studies run the hmadem program per specimen and gather the run folders.
hmadem_library(study USES io analysis)
# Reports: one HTML page of a run, study, voids or fit folder (`hmadem report`), from the files.
hmadem_library(report USES io analysis mix)
# Virtual mix design and calibration (`hmadem design`, `hmadem calibrate`): batches of specimen
# runs through the study machinery, checked with the protocol's scenario reading.
hmadem_library(design USES study protocol report)

# Includes against the layering allowed for now, as "<file under src/hmadem> <included path>"
# (none: the time step takes the particles and the laws since issue 14, not the Scene).
set(HMADEM_LAYERING_EXCEPTIONS)

# The layering file: one line per folder, the folder then every folder it may include.
set(layering_lines)
foreach(folder IN LISTS HMADEM_FOLDERS)
  set(allowed)
  set(pending ${HMADEM_USES_${folder}})
  while(pending)
    list(POP_FRONT pending used)
    if(NOT used IN_LIST allowed)
      list(APPEND allowed ${used})
      list(APPEND pending ${HMADEM_USES_${used}})
    endif()
  endwhile()
  list(SORT allowed)
  list(JOIN allowed " " allowed_text)
  string(APPEND layering_lines "${folder}: ${allowed_text}\n")
endforeach()
foreach(exception IN LISTS HMADEM_LAYERING_EXCEPTIONS)
  string(APPEND layering_lines "except: ${exception}\n")
endforeach()
set(HMADEM_LAYERING_FILE ${PROJECT_BINARY_DIR}/layering.txt CACHE INTERNAL "")
file(WRITE ${HMADEM_LAYERING_FILE}.in "${layering_lines}")
configure_file(${HMADEM_LAYERING_FILE}.in ${HMADEM_LAYERING_FILE} COPYONLY)

file(GLOB_RECURSE layered_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hmadem/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/hmadem/*.cpp)
set(layering_command ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/hmadem
    -DLAYERING_FILE=${HMADEM_LAYERING_FILE} -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set(HMADEM_LAYERING_COMMAND ${layering_command} CACHE INTERNAL "")
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/layering.stamp
                   COMMAND ${layering_command}
                   COMMAND ${CMAKE_COMMAND} -E touch ${PROJECT_BINARY_DIR}/layering.stamp
                   DEPENDS ${layered_files} ${HMADEM_LAYERING_FILE}
                           ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
                   COMMENT "Checking that each src/hmadem folder includes only the folders below it")

# Studies across machines (`mpirun hmadem study`) when Open MPI is installed (libopenmpi-dev);
# without it a study runs on one machine.
# Only the C API is used (from C++): the deprecated C++ bindings are skipped.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(hmadem_study PUBLIC MPI::MPI_CXX)
  target_compile_definitions(hmadem_study PUBLIC HMADEM_HAVE_MPI=1)
endif()
