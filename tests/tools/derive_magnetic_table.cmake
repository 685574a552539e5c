# The committed table src/symmetry/magnetic_table.inc is exactly what tools/derive_magnetic_table.cpp derives
# from the installed spglib's magnetic database and the ISO-MAG symbols (tests/data/magnetic/): re-derive it
# into the build tree and compare byte for byte.
set(_derive_magnetic ${CMAKE_CURRENT_BINARY_DIR}/derive_tables/magnetic_table.inc)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/derive_tables)
add_test(NAME derive_tables_magnetic_committed
         COMMAND sh -c "'$<TARGET_FILE:sgv_derive_magnetic_table>' '${SGV_TEST_DATA}/magnetic/isomag_symbols.tsv' '${_derive_magnetic}' && '${CMAKE_COMMAND}' -E compare_files '${_derive_magnetic}' '${PROJECT_SOURCE_DIR}/src/symmetry/magnetic_table.inc'")
set_tests_properties(derive_tables_magnetic_committed PROPERTIES LABELS tools)
