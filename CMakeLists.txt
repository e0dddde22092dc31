cmake_minimum_required(VERSION 3.25)
project(shimmy VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
# src/output/dtoa.cc: std::to_chars for doubles (C++17, libstdc++ >= 11).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# M_PI, strdup, mkstemp, fileno ... from glibc under strict C17.
add_compile_definitions(_DEFAULT_SOURCE)

option(SHIMMY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHIMMY_WERROR "Treat warnings as errors" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)
find_package(OpenMP REQUIRED COMPONENTS C)
find_package(Threads REQUIRED) # src/output/plot.c's lock

set(SHIMMY_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wstrict-prototypes
    -Wno-sign-conversion)
if(SHIMMY_WERROR)
  list(APPEND SHIMMY_WARNINGS -Werror)
endif()
if(SHIMMY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The library: every module under src/ except the command-line tool.
file(GLOB_RECURSE SHIMMY_LIB_SOURCES CONFIGURE_DEPENDS src/*.c src/*.cc)
list(FILTER SHIMMY_LIB_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(libshimmy STATIC ${SHIMMY_LIB_SOURCES})
set_target_properties(libshimmy PROPERTIES OUTPUT_NAME shimmy)
target_include_directories(libshimmy PUBLIC include PRIVATE src)
target_compile_options(libshimmy PRIVATE $<$<COMPILE_LANGUAGE:C>:${SHIMMY_WARNINGS}>)
target_compile_definitions(libshimmy PRIVATE SHIMMY_VERSION="${PROJECT_VERSION}")
# PLplot is not linked: src/output/plot.c opens it with dlopen when the first
# figure is finished (processes that draw nothing map 12 fewer shared objects).
# Its headers, and its soname and folder as found here, are all the build needs.
find_library(SHIMMY_PLPLOT_LIBRARY NAMES plplot HINTS ${PLPLOT_LIBRARY_DIRS} REQUIRED)
execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${SHIMMY_PLPLOT_LIBRARY}
                OUTPUT_VARIABLE _shm_plplot_dump ERROR_QUIET)
if(_shm_plplot_dump MATCHES "SONAME +([^ \n]+)")
  set(SHIMMY_PLPLOT_SONAME ${CMAKE_MATCH_1})
else()
  set(SHIMMY_PLPLOT_SONAME libplplot.so.17)
endif()
get_filename_component(_shm_plplot_dir ${SHIMMY_PLPLOT_LIBRARY} DIRECTORY)
set_property(SOURCE src/output/plot.c APPEND PROPERTY COMPILE_DEFINITIONS
             SHIMMY_PLPLOT_SONAME="${SHIMMY_PLPLOT_SONAME}" SHIMMY_PLPLOT_DIR="${_shm_plplot_dir}")
target_include_directories(libshimmy SYSTEM PRIVATE ${PLPLOT_INCLUDE_DIRS})
# Dependencies. SHIMMY_STATIC_DEPS (default ON) links the archives Debian
# ships for SUNDIALS, LAPACKE/LAPACK/BLAS (with gfortran's runtime) and inih,
# and libstdc++/libgcc statically: a process then maps 5 shared objects
# instead of 26, which measured ~3x less process-start time
# (docs/benchmarks.md). OFF: the shared libraries, as before.
option(SHIMMY_STATIC_DEPS "Link SUNDIALS, LAPACK, inih, libstdc++ statically" ON)
if(SHIMMY_STATIC_DEPS)
  set(_shm_static_libs lapacke lapack blas inih)
  set(_shm_static_paths "")
  foreach(lib ${_shm_static_libs})
    find_library(SHIMMY_${lib}_A NAMES lib${lib}.a REQUIRED)
    list(APPEND _shm_static_paths ${SHIMMY_${lib}_A})
  endforeach()
  # LAPACK is Fortran: its runtime as archives too (from gcc's library folder).
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libgfortran.a
                  OUTPUT_VARIABLE SHIMMY_GFORTRAN_A OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libquadmath.a
                  OUTPUT_VARIABLE SHIMMY_QUADMATH_A OUTPUT_STRIP_TRAILING_WHITESPACE)
  foreach(a SHIMMY_GFORTRAN_A SHIMMY_QUADMATH_A)
    if(NOT IS_ABSOLUTE "${${a}}" OR NOT EXISTS "${${a}}")
      message(FATAL_ERROR "${${a}} not found (the static LAPACK link needs gfortran's runtime "
                          "archives: apt-get install gfortran, or configure with "
                          "-DSHIMMY_STATIC_DEPS=OFF)")
    endif()
  endforeach()
  # SUNDIALS' archives by path: its exported sunlinsoldense_static target
  # names the *shared* sunmatrixdense in its interface (SUNDIALS 6.4 as
  # Debian ships it), which a -static link (SHIMMY_STATIC_EXE) refuses.
  set(_shm_sundials_paths "")
  foreach(c cvode nvecserial sunlinsoldense sunmatrixdense)
    list(APPEND _shm_sundials_paths $<TARGET_FILE:SUNDIALS::${c}_static>)
  endforeach()
  get_target_property(_shm_sundials_inc SUNDIALS::cvode_static INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(libshimmy SYSTEM PUBLIC ${LAPACKE_INCLUDE_DIRS} ${INIH_INCLUDE_DIRS}
                             ${_shm_sundials_inc})
  target_link_libraries(libshimmy PUBLIC
    ${_shm_static_paths} ${SHIMMY_GFORTRAN_A} ${SHIMMY_QUADMATH_A} ${CMAKE_DL_LIBS}
    ${_shm_sundials_paths} Threads::Threads m -static-libstdc++ -static-libgcc)
else()
  target_link_libraries(libshimmy PUBLIC
    PkgConfig::LAPACKE PkgConfig::INIH ${CMAKE_DL_LIBS}
    SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense
    Threads::Threads m)
endif()

# The command-line tool: a thin client of the public API. Its sweeps run in
# parallel with OpenMP (the library itself has no threads). With GCC,
# SHIMMY_LAZY_OPENMP (default ON) compiles the pragmas but does not link
# libgomp: src/cli/omp_lazy.c opens it at the first parallel loop, so the
# commands without one do not pay its loading (~0.4 ms and ~10 page faults
# a process, measured). OFF, or another compiler: linked as usual.
file(GLOB SHIMMY_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.c src/cli/report/*.c)
option(SHIMMY_LAZY_OPENMP "Load libgomp at the first parallel loop (GCC)" ON)
if(NOT SHIMMY_LAZY_OPENMP OR NOT CMAKE_C_COMPILER_ID STREQUAL "GNU")
  list(FILTER SHIMMY_CLI_SOURCES EXCLUDE REGEX "/src/cli/omp_lazy\\.c$")
endif()
add_executable(shimmy ${SHIMMY_CLI_SOURCES})
target_compile_options(shimmy PRIVATE ${SHIMMY_WARNINGS})
target_compile_definitions(shimmy PRIVATE SHIMMY_VERSION="${PROJECT_VERSION}")
target_link_libraries(shimmy PRIVATE libshimmy)
# SHIMMY_NO_PIE (default ON): a position-dependent executable. A PIE has its
# ~1200 pointers in tables (models, parameters, commands, options...) patched
# by the loader at each start, in pages that become private copies: 5 page
# faults and ~0.15 ms of the 2.6 ms that `shimmy models` takes here. The
# cost: the executable itself (not the libraries) always loads at the same
# address. OFF: the toolchain's default (PIE).
option(SHIMMY_NO_PIE "Link the tool as a position-dependent executable" ON)
if(SHIMMY_NO_PIE)
  target_link_options(shimmy PRIVATE -no-pie)
endif()
if(SHIMMY_LAZY_OPENMP AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
  target_compile_options(shimmy PRIVATE ${OpenMP_C_FLAGS})
  target_link_libraries(shimmy PRIVATE ${CMAKE_DL_LIBS})
else()
  target_link_libraries(shimmy PRIVATE OpenMP::OpenMP_C)
endif()

enable_testing()
add_subdirectory(tests)

# Benchmarks (bench_sim): not built into the tests.
add_subdirectory(bench)
