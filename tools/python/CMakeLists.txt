# The Python module `relayfleet` (docs/python.md): a package whose compiled part, `_relayfleet`,
# binds the libraries (one source file per area, as bindings/*.cpp), and whose pure-Python part
# adds what needs no C++ (tables as pandas frames, the shipped files).
#
# Importable from the build tree: build/python/relayfleet/ holds the package as it is installed,
# so PYTHONPATH=build/python finds it. `cmake --install` puts it into the interpreter's own
# folder for packages below the install prefix (RELAYFLEET_PYTHON_DIR, relative to the prefix):
# with the default prefix /usr/local, Debian's python3 finds it there with no PYTHONPATH.

pybind11_add_module(relayfleet_python MODULE NO_EXTRAS
  bindings/module.cpp
  bindings/convert.cpp
  bindings/errors.cpp
  bindings/scenarios.cpp
  bindings/plans.cpp
  bindings/runs.cpp
  bindings/studies.cpp
)
set_target_properties(relayfleet_python PROPERTIES
  OUTPUT_NAME _relayfleet
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/relayfleet
  CXX_VISIBILITY_PRESET hidden)
target_include_directories(relayfleet_python PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(relayfleet_python PRIVATE relayfleet_study)

# The pure-Python files, copied beside the compiled module on every build.
set(RELAYFLEET_PYTHON_FILES relayfleet/__init__.py relayfleet/tables.py)
set(copied)
foreach(f ${RELAYFLEET_PYTHON_FILES})
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/python/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${PROJECT_BINARY_DIR}/python/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f} VERBATIM)
  list(APPEND copied ${PROJECT_BINARY_DIR}/python/${f})
endforeach()
add_custom_target(relayfleet_python_files ALL DEPENDS ${copied})
add_dependencies(relayfleet_python relayfleet_python_files relayfleet_share)

# Where the interpreter looks for packages, relative to an install prefix: lib/python3.11/
# dist-packages for Debian's (whose default scheme adds local/ to the prefix /usr),
# lib/python3.X/site-packages for others.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import os, sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '/@', 'base': '/@'}); print(os.path.relpath(p, '/@/local' if p.startswith('/@/local/') else '/@'))"
  OUTPUT_VARIABLE relayfleet_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(RELAYFLEET_PYTHON_DIR ${relayfleet_python_dir} CACHE STRING
    "Folder of the Python package below the install prefix")
install(TARGETS relayfleet_python LIBRARY DESTINATION ${RELAYFLEET_PYTHON_DIR}/relayfleet)
install(FILES ${RELAYFLEET_PYTHON_FILES} DESTINATION ${RELAYFLEET_PYTHON_DIR}/relayfleet)
