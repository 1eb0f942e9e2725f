# Fuzz harnesses (issue 17 item 2), one a reader. Built two ways:
#  - with HMADEM_FUZZ (the debug preset, clang): libFuzzer executables for scripts/fuzz, the
#    readers instrumented for coverage (coverage_allowlist.txt), everything under ASan + UBSan;
#  - otherwise (ci preset, GCC): the same harnesses with replay_main.cpp.
# Either way CTest runs each as fuzz.<reader> over the seed corpus (examples/) and
# corpus/<reader>/ (extra seeds, and every input a fuzzer ever found a fault with, kept as a
# regression test); libFuzzer, given files, runs each once.
set(fuzz_examples ${PROJECT_SOURCE_DIR}/examples)
set(seeds_scenario ${fuzz_examples}/*.toml ${fuzz_examples}/clumps/*.toml)
set(seeds_mix ${fuzz_examples}/mixes/*.toml)
set(seeds_study_plan ${fuzz_examples}/study-*.toml)
set(seeds_dynamic_modulus ${fuzz_examples}/mastic/*.csv)
set(seeds_specimen_csv)
set(seeds_clump_template ${fuzz_examples}/clumps/*.csv)
set(seeds_stl)
set(fuzz_readers scenario mix study_plan dynamic_modulus specimen_csv clump_template stl)
set(fuzz_targets)

foreach(reader IN LISTS fuzz_readers)
  set(target fuzz_${reader})
  if(HMADEM_FUZZ)
    add_executable(${target} fuzz_${reader}.cpp fuzz_support.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} fuzz_${reader}.cpp fuzz_support.cpp replay_main.cpp)
  endif()
  target_link_libraries(${target} PRIVATE hmadem_specimen hmadem_protocol hmadem_study)
  target_compile_definitions(${target} PRIVATE HMADEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(inputs)
  if(seeds_${reader})
    file(GLOB inputs CONFIGURE_DEPENDS ${seeds_${reader}})
  endif()
  file(GLOB kept CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${reader}/*)
  list(APPEND inputs ${kept})
  add_test(NAME fuzz.${reader} COMMAND ${target} ${inputs})
  set_tests_properties(fuzz.${reader} PROPERTIES LABELS sanitize-ci)
  list(APPEND fuzz_targets ${target})
  # The same list for scripts/fuzz, which copies it into the working corpus of a fuzzing run.
  list(JOIN inputs "\n" input_lines)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds_${reader}.txt "${input_lines}\n")
endforeach()
# The harnesses, for the sanitizer pass of CI (tests/CMakeLists.txt, target sanitize_ci).
set(fuzz_targets ${fuzz_targets} PARENT_SCOPE)
