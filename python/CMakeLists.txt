# The Python package (python/shimmy): a cffi module compiled against the
# public headers and linked with libshimmy, plus the package's .py files.
#   build/python/shimmy            for the tests (PYTHONPATH=build/python);
#                                  it finds build/libshimmy.so
#   build/python-install/shimmy    the same, finding libshimmy in the
#                                  installed libdir (relative to itself); `cmake --install` puts it
#                                  into SHIMMY_PYTHON_INSTALL_DIR
file(GLOB SHIMMY_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shimmy/*.py)
file(GLOB SHIMMY_PY_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/shimmy/*.h)
set(SHIMMY_PY_BUILD ${CMAKE_CURRENT_SOURCE_DIR}/shimmy/_build.py)

function(shimmy_python_module out rpath stamp)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}/shimmy
    COMMAND ${CMAKE_COMMAND} -E copy ${SHIMMY_PY_SOURCES} ${out}/shimmy/
    COMMAND ${SHIMMY_PYTHON_EXECUTABLE} ${SHIMMY_PY_BUILD} ${out}
            --include ${PROJECT_SOURCE_DIR}/include --include ${PROJECT_BINARY_DIR}/include
            --lib $<TARGET_FILE_DIR:libshimmy> --rpath ${rpath}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${SHIMMY_PY_SOURCES} ${SHIMMY_PY_HEADERS} libshimmy
    COMMENT "Building the Python module in ${out}"
    VERBATIM)
endfunction()

# Debian's python3 looks in /usr/local/lib/python3.X/dist-packages (and, for
# its own packages, /usr/lib/python3/dist-packages).
execute_process(COMMAND ${SHIMMY_PYTHON_EXECUTABLE} -c
                "import sys; print('%d.%d' % sys.version_info[:2])"
                OUTPUT_VARIABLE SHIMMY_PY_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SHIMMY_PYTHON_INSTALL_DIR "lib/python${SHIMMY_PY_VERSION}/dist-packages" CACHE STRING
    "Where cmake --install puts the Python package (relative to the prefix)")
# The installed module finds libshimmy relative to itself, as bin/shimmy does.
file(RELATIVE_PATH SHIMMY_PY_TO_LIB
  ${CMAKE_INSTALL_PREFIX}/${SHIMMY_PYTHON_INSTALL_DIR}/shimmy ${CMAKE_INSTALL_FULL_LIBDIR})
shimmy_python_module(${PROJECT_BINARY_DIR}/python $<TARGET_FILE_DIR:libshimmy>
                     ${PROJECT_BINARY_DIR}/python/.stamp)
shimmy_python_module(${PROJECT_BINARY_DIR}/python-install "$ORIGIN/${SHIMMY_PY_TO_LIB}"
                     ${PROJECT_BINARY_DIR}/python-install/.stamp)
add_custom_target(shimmy_python ALL DEPENDS ${PROJECT_BINARY_DIR}/python/.stamp
                                            ${PROJECT_BINARY_DIR}/python-install/.stamp)

install(DIRECTORY ${PROJECT_BINARY_DIR}/python-install/shimmy
        DESTINATION ${SHIMMY_PYTHON_INSTALL_DIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "*.so"
        PATTERN "_build.py" EXCLUDE PATTERN "__pycache__" EXCLUDE)
