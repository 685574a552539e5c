# clang-format (.clang-format at the root) holds for every C++ source of the project: the check CI runs.
find_program(SGV_CLANG_FORMAT clang-format)
if(NOT SGV_CLANG_FORMAT)
  set(SGV_CLANG_FORMAT clang-format-not-found)
endif()
add_test(NAME clang_format
         COMMAND sh -c "find include src exporters tests tools bench -name '*.cpp' -o -name '*.hpp' | sort | xargs '${SGV_CLANG_FORMAT}' --dry-run --Werror"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(clang_format PROPERTIES LABELS tools)
