# Benchmarks (not tests): see docs/benchmarks.md and bench/sim.sh.
add_executable(bench_sim bench_sim.c)
target_compile_options(bench_sim PRIVATE ${SHIMMY_WARNINGS})
target_link_libraries(bench_sim PRIVATE libshimmy)
# Only the shared libraries it calls (SUNDIALS, libm), not PLplot, LAPACKE,
# inih and OpenMP that libshimmy's other modules need: whole-process timing.
target_link_options(bench_sim PRIVATE -Wl,--as-needed)

add_executable(bench_dtoa bench_dtoa.c)
target_compile_options(bench_dtoa PRIVATE ${SHIMMY_WARNINGS})
target_link_libraries(bench_dtoa PRIVATE libshimmy)
