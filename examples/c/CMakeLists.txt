# The examples against an installed shimmy:
#   cmake -S examples/c -B build-examples -DCMAKE_PREFIX_PATH=/where/shimmy/is/installed
#   cmake --build build-examples && build-examples/simulate
cmake_minimum_required(VERSION 3.16)
project(shimmy_examples LANGUAGES C)

find_package(shimmy 0.1 REQUIRED)

foreach(example simulate critical cycles)
  add_executable(${example} ${example}.c)
  target_link_libraries(${example} PRIVATE shimmy::shimmy)
endforeach()
