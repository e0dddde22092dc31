# Benchmarks (not tests): see docs/benchmarks.md and bench/sim.sh.
add_executable(bench_sim bench_sim.c)
target_compile_options(bench_sim PRIVATE ${SHIMMY_WARNINGS})
target_link_libraries(bench_sim PRIVATE shimmy_internal)
# Whole-process timing: with --as-needed it maps only the shared libraries
# the simulation calls (libc, libm, libstdc++ ...), not PLplot or LAPACK.
target_link_options(bench_sim PRIVATE -Wl,--as-needed)

add_executable(bench_dtoa bench_dtoa.c)
target_compile_options(bench_dtoa PRIVATE ${SHIMMY_WARNINGS})
target_link_libraries(bench_dtoa PRIVATE shimmy_internal)

# The simulation as a function for sim_inproc.py (ctypes, in one Python process).
add_library(bench_inproc MODULE sim_inproc.c)
target_compile_options(bench_inproc PRIVATE ${SHIMMY_WARNINGS})
target_link_libraries(bench_inproc PRIVATE libshimmy)
