# The Python module prehensile (docs/python.md): the package's pure-Python files and the compiled
# prehensile._core, laid out in build/<preset>/python/prehensile so that
# PYTHONPATH=build/release/python imports it from the build tree.
pybind11_add_module(prehensile-python MODULE src/PythonModule.cpp src/Bindings.cpp src/BindGrasp.cpp src/BindAnalysis.cpp
                    src/BindChecks.cpp src/BindBalance.cpp src/BindSweeps.cpp src/BindEvaluate.cpp)
set_target_properties(prehensile-python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/prehensile)
target_link_libraries(prehensile-python PRIVATE Prehensile::core)

set(PREHENSILE_PYTHON_FILES __init__.py errors.py study.py _sampling.py _core.pyi py.typed)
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

# The pytest suites, one ctest each (they run in parallel), on the build tree's package. Python's
# own modules (numpy, pytest, pandas, dask, distributed, h5py) come from .ci/install-deps; a
# missing one fails the test rather than skipping it.
if(PREHENSILE_BUILD_TESTS)
  foreach(suite test_analyze test_grasp test_evaluate test_batch_cli test_study test_threads)
    add_test(NAME python.${suite}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PREHENSILE_SOURCE_DIR=${PROJECT_SOURCE_DIR};PREHENSILE_CLI=$<TARGET_FILE:prehensile-cli>;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 900)
  endforeach()
  set_tests_properties(python.test_study PROPERTIES PROCESSORS 2)
  # The worked study of docs/python.md, smaller, without Dask, into the build tree.
  add_test(NAME python.study_example
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/projects/studies/paper_example_tolerances.py
                   --designs 4000 --serial --output ${PROJECT_BINARY_DIR}/python/study-example)
  set_tests_properties(python.study_example PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
    PASS_REGULAR_EXPRESSION "stable: [0-9.]+% of the designs.*figure: "
    TIMEOUT 600)
endif()
