find_package(GTest REQUIRED)
include(GoogleTest)
find_package(Python3 COMPONENTS Interpreter)

# Every tests/{unit,physics,integration}/test_<module>_*.cpp is one GoogleTest executable. The
# <module> word picks the library it links, so a test builds only what it exercises.
set(engine_modules core geometry neighbor contact motion control)
file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/physics/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/integration/test_*.cpp)
foreach(src IN LISTS test_srcs)
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(kind_dir ${src} DIRECTORY)
  get_filename_component(kind ${kind_dir} NAME)
  string(REGEX REPLACE "^test_([a-z]+).*" "\\1" module ${name})
  if(module IN_LIST engine_modules)
    set(lib hmadem_engine)
  elseif(module MATCHES "^(rheology|mix|analysis|io)$")
    set(lib hmadem_${module})
  else()
    set(lib hmadem_protocol)
  endif()
  set(target ${kind}_${name})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE ${lib} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE HMADEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                HMADEM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${target} TEST_PREFIX "${kind}." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
endforeach()

# Command-line tests: tests/cli/*.sh and *.py get the hmadem binary as first argument and run in
# a scratch folder of their own; they exit non-zero on failure.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.py)
foreach(script IN LISTS cli_tests)
  get_filename_component(name ${script} NAME_WE)
  get_filename_component(ext ${script} EXT)
  set(workdir ${CMAKE_CURRENT_BINARY_DIR}/cli-work/${name})
  file(MAKE_DIRECTORY ${workdir})
  if(ext STREQUAL ".py")
    add_test(NAME cli.${name} COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE:hmadem> ${PROJECT_SOURCE_DIR}
             WORKING_DIRECTORY ${workdir})
  else()
    add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:hmadem> ${PROJECT_SOURCE_DIR}
             WORKING_DIRECTORY ${workdir})
  endif()
endforeach()
