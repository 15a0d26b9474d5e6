# prehensile_test_source_dir(TARGET): gives TARGET the macro PREHENSILE_SOURCE_DIR, the checkout's
# folder as a const char*, defined in one object (SourceDir.cpp) so the target's other files do
# not depend on where the checkout is (a compiler cache then serves them from any checkout).
function(prehensile_test_source_dir target)
  target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/SourceDir.cpp)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/support/SourceDir.cpp TARGET_DIRECTORY ${target}
    PROPERTIES COMPILE_DEFINITIONS "PREHENSILE_SOURCE_DIR_VALUE=\"${PROJECT_SOURCE_DIR}\"")
  target_compile_options(${target} PRIVATE -include ${PROJECT_SOURCE_DIR}/tests/support/SourceDir.h)
endfunction()
