cmake_minimum_required(VERSION 3.25)
project(shimmy VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
# src/output/dtoa.cc: std::to_chars for doubles (C++17, libstdc++ >= 11).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON) # a PIE executable
include(CheckPIESupported)
check_pie_supported()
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
# Its dependencies, as shared libraries (the studies in src/study/ run their
# points in parallel with OpenMP).
target_link_libraries(libshimmy PUBLIC
  PkgConfig::LAPACKE PkgConfig::INIH PkgConfig::PLPLOT
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense
  OpenMP::OpenMP_C Threads::Threads m)
target_link_libraries(libshimmy PUBLIC ${CMAKE_DL_LIBS}) # dlopen: src/models/plugin.c

# The command-line tool: a thin client of the public API.
file(GLOB SHIMMY_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.c src/cli/report/*.c)
add_executable(shimmy ${SHIMMY_CLI_SOURCES})
target_compile_options(shimmy PRIVATE ${SHIMMY_WARNINGS})
target_link_libraries(shimmy PRIVATE libshimmy OpenMP::OpenMP_C)

include(GNUInstallDirs)
install(TARGETS shimmy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

enable_testing()
add_subdirectory(tests)

# Benchmarks (bench_sim): not built into the tests.
add_subdirectory(bench)

# MPI (optional): with it the studies that distribute their points
# (src/study/distribute.c) spread them across the ranks of `mpirun -n N
# shimmy ...`; without it the same commands run threaded.
option(SHIMMY_MPI "Build with MPI when it is found" ON)
if(SHIMMY_MPI)
  find_package(MPI COMPONENTS C QUIET)
endif()
if(SHIMMY_MPI AND MPI_C_FOUND)
  target_link_libraries(libshimmy PUBLIC MPI::MPI_C)
  set_source_files_properties(src/study/distribute.c PROPERTIES COMPILE_DEFINITIONS SHIMMY_HAVE_MPI)
  message(STATUS "shimmy: MPI found (${MPI_C_LIBRARIES})")
endif()
