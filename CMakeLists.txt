cmake_minimum_required(VERSION 3.25)
project(Prehensile VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Stability of frictionless planar enveloping grasps")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PREHENSILE_BUILD_GUI "Build the Qt6 desktop application" ON)
option(PREHENSILE_BUILD_TESTS "Build the tests" ON)
option(PREHENSILE_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(PREHENSILE_BUILD_PYTHON "Build the Python module prehensile (when Python 3 and pybind11 are found)" ON)
option(PREHENSILE_BUILD_FUZZERS "Build the libFuzzer targets (clang only; see docs/fuzzing.md)" OFF)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic)
endif()

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

# The examples where an installed editor finds them (share/prehensile/projects beside bin/), and
# the same place in the build tree, so neither binary carries a path of the source tree.
set(PREHENSILE_DATA_SUBDIR "${CMAKE_INSTALL_DATADIR}/prehensile")
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/${PREHENSILE_DATA_SUBDIR}")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/projects" "${PROJECT_BINARY_DIR}/${PREHENSILE_DATA_SUBDIR}/projects" SYMBOLIC)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/projects/ DESTINATION ${PREHENSILE_DATA_SUBDIR}/projects
        FILES_MATCHING PATTERN "*.json")
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/prehensile)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/prehensile FILES_MATCHING PATTERN "*.md")

# Before any add_test: the Python module's folder registers its suites too.
if(PREHENSILE_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(core)
add_subdirectory(app)
if(PREHENSILE_BUILD_PYTHON)
  # Debian's interpreter unless one is given: it is the one whose numpy, pytest and dask
  # .ci/install-deps installs; a python3 earlier in PATH (pyenv, a virtualenv) may lack them.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "Python 3 development files or pybind11 not found: no Python module")
    set(PREHENSILE_BUILD_PYTHON OFF)
  endif()
endif()
if(PREHENSILE_BUILD_GUI)
  find_package(Qt6 COMPONENTS Widgets Svg PrintSupport Test QUIET)
  find_package(QCustomPlotQt6 QUIET)
  if(Qt6_FOUND)
    add_subdirectory(widgets)
    add_subdirectory(app/gui)
  else()
    message(STATUS "Qt6 not found: building the core and the CLI only")
    set(PREHENSILE_BUILD_GUI OFF)
  endif()
endif()

# A .deb of the editor, the CLI, the examples, the icon, the .desktop file and the MIME type:
# cpack --config build/release/CPackConfig.cmake (tests/package/check-package.sh installs and runs it).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME prehensile)
set(CPACK_PACKAGE_VENDOR "Prehensile")
set(CPACK_PACKAGE_CONTACT "Prehensile developers <prehensile@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "A design tool for the quasi-static stability of planar enveloping grasps: \
an editor and a command-line analyser of the grasp stiffness, its eigenvalues and sensitivities.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module needs python3 and numpy; its studies pandas and dask. The editor and the CLI
# need none of them.
if(PREHENSILE_BUILD_PYTHON)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-numpy")
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-pandas, python3-dask, python3-distributed, python3-h5py, python3-tqdm")
endif()
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY "${PROJECT_BINARY_DIR}/package")
include(CPack)

if(PREHENSILE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
