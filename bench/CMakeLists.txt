# Benchmarks (not tests): see docs/benchmarks.md and bench/sim.sh.
add_executable(bench_sim bench_sim.c)
target_compile_options(bench_sim PRIVATE ${SHIMMY_WARNINGS})
target_link_libraries(bench_sim PRIVATE libshimmy)
# A dynamic program, unlike the static shimmy: with SHIMMY_STATIC_DEPS (the
# default) its libraries are archives and PLplot is opened only for figures,
# so it maps libc and libm (with --as-needed, nothing else if
# SHIMMY_STATIC_DEPS=OFF brings shared ones): whole-process timing.
target_link_options(bench_sim PRIVATE -Wl,--as-needed)

add_executable(bench_dtoa bench_dtoa.c)
target_compile_options(bench_dtoa PRIVATE ${SHIMMY_WARNINGS})
target_link_libraries(bench_dtoa PRIVATE libshimmy)
