# One test program per module (tests/test_<module>.c), plus CLI tests (tests/cli/*.sh).
file(GLOB SHIMMY_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${SHIMMY_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${SHIMMY_WARNINGS})
  target_link_libraries(${name} PRIVATE libshimmy OpenMP::OpenMP_C) # test_ode's threads
  if(name MATCHES "^test_study_") # the studies are checked against the CLI's CSV
    add_test(NAME ${name} COMMAND ${name} $<TARGET_FILE:shimmy>)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "OMP_NUM_THREADS=2;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
endforeach()

file(GLOB SHIMMY_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(src ${SHIMMY_CLI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${src} $<TARGET_FILE:shimmy> ${CMAKE_CURRENT_SOURCE_DIR})
  # fontconfig (behind PNG/PDF text) keeps process-wide caches: see lsan.supp
  set_tests_properties(cli_${name} PROPERTIES ENVIRONMENT
    "OMP_NUM_THREADS=2;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  if(name STREQUAL "test_report_render") # Chromium: once, not again under the sanitizers
    set_tests_properties(cli_${name} PROPERTIES LABELS slow)
  endif()
endforeach()

# The snapshot set: every command's outputs as recorded (tests/snapshot/).
# Not under the sanitizers (a minute of real work, slower there).
add_test(NAME cli_snapshot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/snapshot/check.sh $<TARGET_FILE:shimmy>)
set_tests_properties(cli_snapshot PROPERTIES LABELS snapshot)

# libFuzzer targets: only in a clang build with -DSHIMMY_FUZZ=ON (make fuzz).
if(SHIMMY_FUZZ)
  add_subdirectory(fuzz)
endif()
