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
# The studies (src/study/) run their points in parallel with OpenMP. The
# executables bring the runtime (linked, or loaded by src/cli/omp_lazy.c).
target_compile_options(libshimmy PRIVATE ${OpenMP_C_FLAGS})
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
# and libstdc++/libgcc statically: a process then mapped 17 shared objects
# instead of 28 (5 once PLplot was opened only for figures, and none in the
# static `shimmy`), `shimmy models` 13.7 -> 7.7 ms CPU (docs/benchmarks.md,
# session 1). OFF: the shared libraries, as before.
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
# parallel with OpenMP (the library itself has no threads). Its sources are
# compiled once (shimmy_cli) and linked into one or two executables:
#
# SHIMMY_STATIC_EXE (default ON): `shimmy` is a fully static executable
# (-static: no dynamic loader, no shared object to map and relocate; glibc,
# libm, libgomp, LAPACK with gfortran's runtime, SUNDIALS, libstdc++ all
# linked in): measured ~0.7 ms (`--version`) to ~1.3 ms (the simulation
# benchmark) and ~35 page faults less a process than the dynamic one
# (docs/benchmarks.md, "Static executable"). It has no PLplot: PLplot
# exists only as shared libraries, and a static glibc cannot dlopen them
# safely, so its copy of src/output/plot.c is compiled without dlopen
# (SHIMMY_NO_PLPLOT). A run that draws a figure (--plot, or `report`) is
# handed, before anything is computed or written, to `shimmy-plot` beside it
# (or $SHIMMY_PLOT_EXE, or libexec/shimmy/shimmy-plot when installed): the
# dynamic build of the same sources, exactly as the single tool is built
# with OFF (src/cli/twin.c). Needs GCC with glibc's and gcc's static
# archives (libc.a, libgomp.a) and SHIMMY_STATIC_DEPS. Under SHIMMY_SANITIZE
# (the sanitizers need the dynamic loader) it is off by itself.
# OFF: one dynamic `shimmy`, which draws figures itself.
#
# The dynamic tool: with GCC, SHIMMY_LAZY_OPENMP (default ON) compiles the
# pragmas but does not link libgomp: src/cli/omp_lazy.c opens it at the
# first parallel loop, so the commands without one do not pay its loading
# (~0.4 ms and ~16 page faults a process, measured). OFF, or another
# compiler: linked as usual. (The static `shimmy` links libgomp.a: nothing
# to load, only its initialisation runs in every process: a read of
# /sys/devices/system/cpu/possible and sched_getaffinity.)
file(GLOB SHIMMY_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.c src/cli/report/*.c)
list(FILTER SHIMMY_CLI_SOURCES EXCLUDE REGEX "/src/cli/(main|omp_lazy|twin)\\.c$")
add_library(shimmy_cli OBJECT ${SHIMMY_CLI_SOURCES})
target_compile_options(shimmy_cli PRIVATE ${SHIMMY_WARNINGS} ${OpenMP_C_FLAGS})
target_link_libraries(shimmy_cli PRIVATE libshimmy) # its headers

option(SHIMMY_STATIC_EXE "Build shimmy as a static executable, with shimmy-plot for figures" ON)
option(SHIMMY_LAZY_OPENMP "Load libgomp at the first parallel loop (GCC)" ON)
set(_shm_static_exe ${SHIMMY_STATIC_EXE})
if(_shm_static_exe)
  if(SHIMMY_SANITIZE)
    set(_shm_why "the sanitizers need the dynamic loader")
  elseif(NOT CMAKE_C_COMPILER_ID STREQUAL "GNU")
    set(_shm_why "it is set up for GCC")
  elseif(NOT SHIMMY_STATIC_DEPS)
    set(_shm_why "it needs SHIMMY_STATIC_DEPS")
  endif()
  if(DEFINED _shm_why)
    message(STATUS "SHIMMY_STATIC_EXE: off, ${_shm_why}: one dynamic shimmy")
    set(_shm_static_exe OFF)
  endif()
endif()
set(SHIMMY_STATIC_TOOL ${_shm_static_exe}) # for tests/: shimmy is static, shimmy-plot its twin

# SHIMMY_NO_PIE (default ON): position-dependent executables. A PIE has its
# ~1200 pointers in tables (models, parameters, commands, options...) patched
# by the loader at each start, in pages that become private copies: 5 page
# faults and ~0.15 ms of the 2.6 ms that `shimmy models` takes here. The
# cost: the executable itself (not the libraries) always loads at the same
# address. OFF: the toolchain's default (PIE). (The static `shimmy` is
# position-dependent either way.)
option(SHIMMY_NO_PIE "Link the tool as a position-dependent executable" ON)

# The dynamic tool: `shimmy`, or with SHIMMY_STATIC_EXE its twin `shimmy-plot`.
if(_shm_static_exe)
  set(_shm_dynamic_name shimmy-plot)
else()
  set(_shm_dynamic_name shimmy)
endif()
add_executable(${_shm_dynamic_name} src/cli/main.c)
target_compile_options(${_shm_dynamic_name} PRIVATE ${SHIMMY_WARNINGS})
target_link_libraries(${_shm_dynamic_name} PRIVATE shimmy_cli libshimmy)
if(SHIMMY_NO_PIE)
  target_link_options(${_shm_dynamic_name} PRIVATE -no-pie)
endif()
if(SHIMMY_LAZY_OPENMP AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
  target_sources(${_shm_dynamic_name} PRIVATE src/cli/omp_lazy.c)
  target_link_libraries(${_shm_dynamic_name} PRIVATE ${CMAKE_DL_LIBS})
else()
  target_link_libraries(${_shm_dynamic_name} PRIVATE OpenMP::OpenMP_C)
endif()

include(GNUInstallDirs)
if(_shm_static_exe)
  foreach(a libgomp.a libc.a libgcc_eh.a libgcc.a)
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=${a}
                    OUTPUT_VARIABLE _shm_a OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${_shm_a}" OR NOT EXISTS "${_shm_a}")
      message(FATAL_ERROR "${a} not found: the static shimmy needs it (glibc's libc6-dev, "
                          "gcc's libgcc-N-dev; or configure with -DSHIMMY_STATIC_EXE=OFF)")
    endif()
    string(MAKE_C_IDENTIFIER "${a}" _shm_id)
    set(SHIMMY_${_shm_id} ${_shm_a})
  endforeach()
  # Threads in a static glibc >= 2.34: pthread_* live in libc.a itself
  # (libpthread.a is an empty stub, so the old --whole-archive -lpthread does
  # nothing). gcc's thread layer (gthr-posix.h) in libgfortran and libgcc_eh
  # refers to pthread_mutex_destroy & co. *weakly* and takes threads as
  # present when __pthread_key_create is linked, which it is (libgomp, libc).
  # A weak reference does not pull a member out of an archive, so nothing
  # defined the functions only libgfortran used: pthread_mutex_destroy was
  # address 0, called by libgfortran's close_units at exit, in every
  # process: the crash at exit. Every pthread function those archives name
  # weakly is therefore made undefined here, so that libc.a supplies it.
  set(_shm_force_pthread "")
  foreach(a ${SHIMMY_GFORTRAN_A} ${SHIMMY_libgcc_eh_a} ${SHIMMY_libgcc_a})
    execute_process(COMMAND ${CMAKE_NM} ${a} OUTPUT_VARIABLE _shm_nm ERROR_QUIET)
    string(REGEX MATCHALL "[ \t]w (__)?pthread_[A-Za-z0-9_]+" _shm_weak "${_shm_nm}")
    foreach(w ${_shm_weak})
      string(REGEX REPLACE "^[ \t]w " "" w "${w}")
      list(APPEND _shm_force_pthread "-Wl,--undefined=${w}")
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES _shm_force_pthread)
  if(NOT _shm_force_pthread MATCHES "pthread_mutex_destroy")
    message(FATAL_ERROR "found no weak pthread references in ${SHIMMY_GFORTRAN_A} "
                        "(${CMAKE_NM}): the static shimmy would crash at exit")
  endif()
  # plot.c without dlopen, linked ahead of libshimmy so that the archive's
  # own plot.c.o (with dlopen) is never pulled in (it would clash).
  add_library(shimmy_plot_off OBJECT src/output/plot.c)
  target_compile_definitions(shimmy_plot_off PRIVATE SHIMMY_NO_PLPLOT)
  target_compile_options(shimmy_plot_off PRIVATE ${SHIMMY_WARNINGS})
  target_include_directories(shimmy_plot_off PRIVATE include)
  target_include_directories(shimmy_plot_off SYSTEM PRIVATE ${PLPLOT_INCLUDE_DIRS})

  add_executable(shimmy src/cli/main.c src/cli/twin.c)
  target_compile_options(shimmy PRIVATE ${SHIMMY_WARNINGS})
  # The twin, as installed (below), relative to the folder of bin/shimmy.
  file(RELATIVE_PATH _shm_twin_rel "${CMAKE_INSTALL_FULL_BINDIR}"
       "${CMAKE_INSTALL_FULL_LIBEXECDIR}/shimmy/shimmy-plot")
  target_compile_definitions(shimmy PRIVATE SHIMMY_STATIC_TOOL SHIMMY_PLOT_TWIN="shimmy-plot"
                             SHIMMY_PLOT_TWIN_REL="${_shm_twin_rel}")
  target_link_libraries(shimmy PRIVATE shimmy_cli shimmy_plot_off libshimmy ${SHIMMY_libgomp_a})
  # The link warns once: "Using 'dlopen' in statically linked applications"
  # from libgomp.a(target.o), its loader of offloading plugins
  # (gomp_target_init), linked because the loop code refers to the task code
  # and that to target.o. It runs only for OpenMP device constructs and
  # device queries, which shimmy has none of (checked: not reached by the
  # sweeps, with OMP_DISPLAY_ENV=verbose or OMP_TARGET_OFFLOAD=mandatory).
  # No other static-glibc warning (getpwnam, NSS, iconv...) comes up.
  set(SHIMMY_STATIC_LINK_OPTIONS ${_shm_force_pthread}) # for tests/
  target_link_options(shimmy PRIVATE -static -no-pie ${SHIMMY_STATIC_LINK_OPTIONS})
  # Built whenever shimmy is: figures need it.
  add_dependencies(shimmy shimmy-plot)
  install(TARGETS shimmy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(TARGETS shimmy-plot RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/shimmy)
else()
  install(TARGETS shimmy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

enable_testing()
add_subdirectory(tests)

# Benchmarks (bench_sim): not built into the tests.
add_subdirectory(bench)
