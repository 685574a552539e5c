# Derivation tools: they regenerate the committed tables in src/symmetry/*.inc from spglib and gemmi.
#   cmake --build build --target sgv_derive_tables
#   build/tools/sgv_derive_tables src/symmetry/settings_table.inc src/symmetry/generator_table.inc \
#       src/symmetry/plane_group_table.inc
#   build/tools/sgv_derive_tables --subperiodic tests/data/subperiodic src/symmetry/subperiodic_table.inc
add_executable(sgv_derive_tables derive_tables.cpp)
target_link_libraries(sgv_derive_tables PRIVATE PkgConfig::SPGLIB)
target_include_directories(sgv_derive_tables PRIVATE ${GEMMI_INCLUDE_DIR})
# The magnetic table (1651 types, generators with time reversal) from spglib and ISO-MAG:
#   build/tools/sgv_derive_magnetic_table tests/data/magnetic/isomag_symbols.tsv src/symmetry/magnetic_table.inc
add_executable(sgv_derive_magnetic_table derive_magnetic_table.cpp)
target_link_libraries(sgv_derive_magnetic_table PRIVATE PkgConfig::SPGLIB)
