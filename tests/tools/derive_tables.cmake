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

# The subperiodic groups' table, src/symmetry/subperiodic_table.inc, is what the same tool derives from the
# independent table of their operations in tests/data/subperiodic/ (and spglib's identification).
add_test(NAME derive_tables_subperiodic_table_committed
         COMMAND sh -c "'$<TARGET_FILE:sgv_derive_tables>' --subperiodic '${PROJECT_SOURCE_DIR}/tests/data/subperiodic' '${_derive_dir}/subperiodic_table.inc' && '${CMAKE_COMMAND}' -E compare_files '${_derive_dir}/subperiodic_table.inc' '${PROJECT_SOURCE_DIR}/src/symmetry/subperiodic_table.inc'")
set_tests_properties(derive_tables_subperiodic_table_committed PROPERTIES LABELS tools)

# ITA's Wyckoff letters and representatives, src/symmetry/wyckoff_table.inc, are what tools/derive_wyckoff_table.py
# derives from spglib's Wyckoff.csv (tests/data/wyckoff/).
find_program(SGV_PYTHON3 python3)
if(NOT SGV_PYTHON3)
  set(SGV_PYTHON3 python3-not-found)
endif()
add_test(NAME derive_tables_wyckoff_committed
         COMMAND sh -c "'${SGV_PYTHON3}' '${PROJECT_SOURCE_DIR}/tools/derive_wyckoff_table.py' '${PROJECT_SOURCE_DIR}/tests/data/wyckoff/Wyckoff.csv' > '${_derive_dir}/wyckoff_table.inc' && '${CMAKE_COMMAND}' -E compare_files '${_derive_dir}/wyckoff_table.inc' '${PROJECT_SOURCE_DIR}/src/symmetry/wyckoff_table.inc'")
set_tests_properties(derive_tables_wyckoff_committed PROPERTIES LABELS tools)

# ITE's Wyckoff letters and representatives of the layer and rod groups, src/symmetry/subperiodic_wyckoff_table.inc,
# are what tools/derive_subperiodic_wyckoff_table.py derives from PyXtal's tables (tests/data/subperiodic/pyxtal/).
add_test(NAME derive_tables_subperiodic_wyckoff_committed
         COMMAND sh -c "'${SGV_PYTHON3}' '${PROJECT_SOURCE_DIR}/tools/derive_subperiodic_wyckoff_table.py' '${PROJECT_SOURCE_DIR}/tests/data/subperiodic/pyxtal' > '${_derive_dir}/subperiodic_wyckoff_table.inc' && '${CMAKE_COMMAND}' -E compare_files '${_derive_dir}/subperiodic_wyckoff_table.inc' '${PROJECT_SOURCE_DIR}/src/symmetry/subperiodic_wyckoff_table.inc'")
set_tests_properties(derive_tables_subperiodic_wyckoff_committed PROPERTIES LABELS tools)
