# The Python module prehensile (docs/python.md): the package's pure-Python files and the compiled
# prehensile._core, laid out in build/<preset>/python/prehensile so that
# PYTHONPATH=build/release/python imports it from the build tree.
pybind11_add_module(prehensile-python MODULE src/PythonModule.cpp)
set_target_properties(prehensile-python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/prehensile)
target_link_libraries(prehensile-python PRIVATE Prehensile::core)

set(PREHENSILE_PYTHON_FILES __init__.py errors.py study.py _core.pyi py.typed)
foreach(file ${PREHENSILE_PYTHON_FILES})
  configure_file(prehensile/${file} ${PROJECT_BINARY_DIR}/python/prehensile/${file} COPYONLY)
endforeach()

# Installed where Debian's python3 looks: /usr/lib/python3/dist-packages/prehensile.
set(PREHENSILE_PYTHON_INSTALL_DIR "lib/python3/dist-packages/prehensile" CACHE STRING
    "Where the Python package is installed, relative to the prefix")
install(TARGETS prehensile-python LIBRARY DESTINATION ${PREHENSILE_PYTHON_INSTALL_DIR})
foreach(file ${PREHENSILE_PYTHON_FILES})
  install(FILES prehensile/${file} DESTINATION ${PREHENSILE_PYTHON_INSTALL_DIR})
endforeach()
