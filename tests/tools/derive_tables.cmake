# The committed tables in src/symmetry/*.inc are exactly what tools/derive_tables.cpp derives from the installed
# spglib and gemmi: re-derive them into the build tree and compare byte for byte.
set(_derive_dir ${CMAKE_CURRENT_BINARY_DIR}/derive_tables)
file(MAKE_DIRECTORY ${_derive_dir})
add_test(NAME derive_tables_run
         COMMAND sgv_derive_tables ${_derive_dir}/settings_table.inc ${_derive_dir}/generator_table.inc
                 ${_derive_dir}/plane_group_table.inc)
set_tests_properties(derive_tables_run PROPERTIES FIXTURES_SETUP derive_tables LABELS tools)
foreach(_t settings_table generator_table plane_group_table)
  add_test(NAME derive_tables_${_t}_committed
           COMMAND ${CMAKE_COMMAND} -E compare_files ${_derive_dir}/${_t}.inc
                   ${PROJECT_SOURCE_DIR}/src/symmetry/${_t}.inc)
  set_tests_properties(derive_tables_${_t}_committed PROPERTIES FIXTURES_REQUIRED derive_tables LABELS tools)
endforeach()
