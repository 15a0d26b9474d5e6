# libprehensile-core: C++20 + Eigen + a JSON library. No Qt.
#
# One static library per folder, prehensile-core-<folder>, each linking the folder below it, in the
# order of the layer table (.ci/layers.txt, the line "core:"). A folder's sources see only the
# headers of their own folder and of the folders below it: each target's include path is a folder
# of the build tree holding links to just those source folders (layers/<folder>/), so an include
# of a folder above ("quality/LoadMargin.h" from mechanics) does not compile. prehensile-core is
# the umbrella the rest of the tree links: every folder, with core/ on the include path.
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(box2d 2.4 REQUIRED)
find_package(Qhull REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)

file(STRINGS ${PROJECT_SOURCE_DIR}/.ci/layers.txt prehensile_layer_lines REGEX "^core:")
string(REGEX REPLACE "^core:[ ]*" "" prehensile_core_layers "${prehensile_layer_lines}")
string(REPLACE " " ";" prehensile_core_layers "${prehensile_core_layers}")
set(PREHENSILE_CORE_LAYERS ${prehensile_core_layers} CACHE INTERNAL "The core's folders, lowest first")

# The include folder of a target in layer `folder`: links to that folder and every folder below.
function(prehensile_core_layer_includes folder out)
  set(dir ${PROJECT_BINARY_DIR}/core/layers/${folder})
  file(MAKE_DIRECTORY ${dir})
  foreach(layer IN LISTS PREHENSILE_CORE_LAYERS)
    if(NOT EXISTS ${dir}/${layer})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/core/${layer} ${dir}/${layer} SYMBOLIC)
    endif()
    if(layer STREQUAL folder)
      break()
    endif()
  endforeach()
  set(${out} ${dir} PARENT_SCOPE)
endfunction()

# prehensile-core-<folder> from the sources given (relative to core/<folder>/), linked to the
# folder below it in the layer table.
function(prehensile_core_layer folder)
  list(FIND PREHENSILE_CORE_LAYERS ${folder} rank)
  if(rank LESS 0)
    message(FATAL_ERROR "core/${folder}: not a folder of the layer table (.ci/layers.txt)")
  endif()
  set(target prehensile-core-${folder})
  add_library(${target} STATIC ${ARGN})
  prehensile_core_layer_includes(${folder} includes)
  target_include_directories(${target} PRIVATE ${includes})
  target_link_libraries(${target} PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers)
  if(rank GREATER 0)
    math(EXPR below "${rank} - 1")
    list(GET PREHENSILE_CORE_LAYERS ${below} lower)
    target_link_libraries(${target} PUBLIC prehensile-core-${lower})
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # Position-independent for the Python module, but a static library: nothing ever interposes one
  # of its functions, and saying so lets the compiler inline and specialise calls inside a file as
  # it does without -fPIC (docs/performance.md).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
endfunction()

foreach(layer IN LISTS PREHENSILE_CORE_LAYERS)
  add_subdirectory(${layer})
endforeach()

add_library(prehensile-core INTERFACE)
add_library(Prehensile::core ALIAS prehensile-core)
target_include_directories(prehensile-core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(layer IN LISTS PREHENSILE_CORE_LAYERS)
  target_link_libraries(prehensile-core INTERFACE prehensile-core-${layer})
endforeach()
