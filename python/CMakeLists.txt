# The Python module (issue 19): `import hmadem` for Debian's Python 3 (python3-pybind11,
# pybind11-dev). The build folder's python/ holds the package: PYTHONPATH=build/<preset>/python.
# It is built for the system interpreter (/usr/bin/python3), which has Debian's numpy, even when
# another python (pyenv, a venv) comes first on PATH.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "hmadem: pybind11 not found (Debian pybind11-dev): no Python module")
  return()
endif()
pybind11_add_module(hmadem_python_core MODULE hmadem_python.cpp bind_formulas.cpp)
set_target_properties(hmadem_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY
                                                    ${CMAKE_CURRENT_BINARY_DIR}/hmadem)
target_link_libraries(hmadem_python_core PRIVATE hmadem_report hmadem_protocol hmadem_study)
# The pure-Python part of the package sits beside the extension in the build folder, copied again
# whenever a .py file changes (building hmadem_python_core builds it).
set(hmadem_python_sources __init__.py formulas.py commands.py)
set(hmadem_python_copies)
foreach(file IN LISTS hmadem_python_sources)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/hmadem/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/hmadem/${file}
                             ${CMAKE_CURRENT_BINARY_DIR}/hmadem/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hmadem/${file})
  list(APPEND hmadem_python_copies ${CMAKE_CURRENT_BINARY_DIR}/hmadem/${file})
endforeach()
add_custom_target(hmadem_python_files ALL DEPENDS ${hmadem_python_copies})
add_dependencies(hmadem_python_core hmadem_python_files)
set(HMADEM_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(HMADEM_PYTHON_INTERPRETER ${PYTHON_EXECUTABLE} PARENT_SCOPE)
