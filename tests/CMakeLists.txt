find_package(GTest REQUIRED)
include(GoogleTest)
find_package(Python3 COMPONENTS Interpreter)
# Python tests need Debian's python3-vtk9 and matplotlib, installed for the system interpreter,
# which a python first on PATH (pyenv, venv) may lack.
set(hmadem_python ${Python3_EXECUTABLE})
execute_process(COMMAND ${hmadem_python} -c "import vtkmodules.vtkIOXML" RESULT_VARIABLE vtk_missing
                OUTPUT_QUIET ERROR_QUIET)
if(vtk_missing AND EXISTS /usr/bin/python3)
  set(hmadem_python /usr/bin/python3)
endif()

# Every tests/{unit,physics,integration}/test_<module>_*.cpp is one GoogleTest executable. It
# links the library of its <module> (hmadem_<module>, one per src/hmadem folder) and those of the
# folders it includes besides, directly or through a header of its own folder or tests/support
# (a physics test of contact/ drives a Simulation of engine/ through support/scene_builders.hpp),
# so a test builds only what it exercises.
function(hmadem_test_folders src out)
  file(STRINGS ${src} includes REGEX "^#include \"")
  set(folders)
  get_filename_component(dir ${src} DIRECTORY)
  foreach(include IN LISTS includes)
    if(include MATCHES "^#include \"hmadem/([a-z_]+)/")
      list(APPEND folders ${CMAKE_MATCH_1})
    elseif(include MATCHES "^#include \"([^\"]+\\.hpp)\"" AND EXISTS ${dir}/${CMAKE_MATCH_1})
      hmadem_test_folders(${dir}/${CMAKE_MATCH_1} more)
      list(APPEND folders ${more})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES folders)
  set(${out} ${folders} PARENT_SCOPE)
endfunction()

# The sanitizer pass of CI (`scripts/test --sanitize-ci`, run by .ci/run): the test programs and
# command-line tests listed in tests/sanitize-ci.txt carry the label sanitize-ci, and the target
# sanitize_ci builds only what they need (the whole suite under the sanitizers does not fit CI).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/sanitize-ci.txt sanitize_ci_lines)
set(sanitize_ci_names)
foreach(line IN LISTS sanitize_ci_lines)
  string(REGEX REPLACE "#.*" "" line "${line}")
  string(STRIP "${line}" line)
  if(line)
    list(APPEND sanitize_ci_names ${line})
  endif()
endforeach()
set(sanitize_ci_found)
set(sanitize_ci_targets hmadem)

file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/physics/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/integration/test_*.cpp)
foreach(src IN LISTS test_srcs)
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(kind_dir ${src} DIRECTORY)
  get_filename_component(kind ${kind_dir} NAME)
  string(REGEX REPLACE "^test_([a-z]+).*" "\\1" module ${name})
  if(NOT TARGET hmadem_${module})
    message(FATAL_ERROR "${src}: test_<module>_*.cpp names no src/hmadem folder (${module})")
  endif()
  hmadem_test_folders(${src} included)
  set(lib hmadem_${module})
  foreach(folder IN LISTS included)
    list(APPEND lib hmadem_${folder})
  endforeach()
  list(REMOVE_DUPLICATES lib)
  set(target ${kind}_${name})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE ${lib} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE HMADEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                HMADEM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  set(labels)
  if(target IN_LIST sanitize_ci_names)
    set(labels LABELS sanitize-ci)
    list(APPEND sanitize_ci_found ${target})
    list(APPEND sanitize_ci_targets ${target})
  endif()
  gtest_discover_tests(${target} TEST_PREFIX "${kind}." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" ${labels})
endforeach()

# Command-line tests: tests/cli/*.sh and *.py get the hmadem binary as first argument and run in
# a scratch folder of their own; they exit non-zero on failure.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.py)
foreach(script IN LISTS cli_tests)
  get_filename_component(name ${script} NAME_WE)
  get_filename_component(ext ${script} EXT)
  set(workdir ${CMAKE_CURRENT_BINARY_DIR}/cli-work/${name})
  set(fresh_dir ${CMAKE_CURRENT_SOURCE_DIR}/support/fresh_dir.sh)
  if(ext STREQUAL ".py")
    add_test(NAME cli.${name} COMMAND bash ${fresh_dir} ${workdir} ${hmadem_python} ${script}
                                      $<TARGET_FILE:hmadem> ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME cli.${name} COMMAND bash ${fresh_dir} ${workdir} bash ${script}
                                      $<TARGET_FILE:hmadem> ${PROJECT_SOURCE_DIR})
  endif()
  if(cli.${name} IN_LIST sanitize_ci_names)
    set_tests_properties(cli.${name} PROPERTIES LABELS sanitize-ci)
    list(APPEND sanitize_ci_found cli.${name})
  endif()
endforeach()

# VTK files read back by VTK's own reader (issue 2). io.vtk_readback.write runs the io VTK test
# with HMADEM_VTK_SAMPLE_DIR set, so it keeps its sample files (particles, walls, a snapshot
# series, expected.json) there; io.vtk_readback then reads them with vtkXMLPolyDataReader
# (Debian python3-vtk9, installed for the system interpreter, which a PATH python may lack).
if(TARGET unit_test_io_vtk)
  set(vtk_python ${hmadem_python})
  set(vtk_sample_dir ${CMAKE_CURRENT_BINARY_DIR}/vtk-readback)
  add_test(NAME io.vtk_readback.write
           COMMAND unit_test_io_vtk --gtest_filter=VtkWriter.SampleReadsBackBitForBit)
  set_tests_properties(io.vtk_readback.write PROPERTIES FIXTURES_SETUP vtk_sample
                       ENVIRONMENT "HMADEM_VTK_SAMPLE_DIR=${vtk_sample_dir}")
  add_test(NAME io.vtk_readback
           COMMAND ${vtk_python} ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_io_vtk_readback.py ${vtk_sample_dir})
  set_tests_properties(io.vtk_readback PROPERTIES FIXTURES_REQUIRED vtk_sample)
endif()

# The include layering of src/hmadem (src/CMakeLists.txt, cmake/check_layering.cmake), which the
# build also checks; and the check itself, on a tree that breaks it on purpose.
add_test(NAME layering.includes COMMAND ${HMADEM_LAYERING_COMMAND})
add_test(NAME layering.catches_wrong_include
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/support/layering/hmadem
                 -DLAYERING_FILE=${CMAKE_CURRENT_SOURCE_DIR}/support/layering/layering.txt
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering.catches_wrong_include PROPERTIES PASS_REGULAR_EXPRESSION
  "include layering: 2 error.*\"\\.\\./engine/scene\\.hpp\" is not of the form.*core/particles\\.hpp: includes hmadem/engine/scene\\.hpp, but core/ may include only core")

# Fuzz harnesses of the readers, replayed over their seed and regression corpus (tests/fuzz);
# every replay is in the sanitizer pass of CI.
add_subdirectory(fuzz)

foreach(name IN LISTS sanitize_ci_names)
  if(NOT name IN_LIST sanitize_ci_found)
    message(FATAL_ERROR "tests/sanitize-ci.txt: '${name}' is neither a test program "
                        "(<kind>_test_<module>_*) nor a command-line test (cli.<script name>)")
  endif()
endforeach()
add_custom_target(sanitize_ci)
add_dependencies(sanitize_ci ${sanitize_ci_targets} ${fuzz_targets})

# The Python module (python/, issue 19): pytest under the interpreter it was built for.
if(HMADEM_PYTHON_DIR)
  add_test(NAME python.module
           COMMAND ${HMADEM_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set(python_env "PYTHONPATH=${HMADEM_PYTHON_DIR}" "HMADEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "OMP_NUM_THREADS=1")
  if(HMADEM_SANITIZE)
    # A sanitized extension module needs the ASan runtime in the uninstrumented interpreter, and
    # the interpreter's own allocations are not ours to report; the hmadem processes it starts
    # go through tests/support/unpreloaded.sh, which takes both back.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(wrapper ${CMAKE_CURRENT_SOURCE_DIR}/support/unpreloaded.sh)
    list(APPEND python_env "LD_PRELOAD=${asan_runtime}" "HMADEM_BINARY=${wrapper}"
                "HMADEM_BIN=${wrapper}" "HMADEM_SANITIZED_BINARY=$<TARGET_FILE:hmadem>")
    set_property(TEST python.module PROPERTY ENVIRONMENT_MODIFICATION
      "ASAN_OPTIONS=string_append::detect_leaks=0")
  else()
    list(APPEND python_env "HMADEM_BINARY=$<TARGET_FILE:hmadem>")
  endif()
  set_property(TEST python.module PROPERTY ENVIRONMENT ${python_env})
endif()
