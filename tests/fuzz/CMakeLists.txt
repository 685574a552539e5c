# libFuzzer harnesses (clang only: configure with CXX=clang++ -DSGV_FUZZ=ON; scripts/fuzz.sh does it).
# Each tests/fuzz/fuzz_<name>.cpp becomes build-fuzz/fuzz_<name>; its seed corpus is tests/fuzz/<name>/corpus.
file(GLOB _fuzz CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${_fuzz})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # The symbol and triplet parsers need only the symmetry stage; a harness of another stage links that stage.
  set(_lib sgv_symmetry)
  if(name MATCHES "cif|structure")
    set(_lib sgv_structure)
  elseif(name MATCHES "point_group")
    set(_lib sgv_scene)  # also parses scene layer names
  elseif(name MATCHES "cli")
    set(_lib sgv_cli)
  endif()
  target_link_libraries(${name} PRIVATE ${_lib})
  target_include_directories(${name} PRIVATE ${GEMMI_INCLUDE_DIR} ${PEGTL_INCLUDE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
