# libFuzzer harnesses (clang only: configure with CXX=clang++ -DSGV_FUZZ=ON; scripts/fuzz.sh does it).
# Each tests/fuzz/fuzz_<name>.cpp becomes build-fuzz/fuzz_<name>; its seed corpus is tests/fuzz/<name>/corpus.
file(GLOB _fuzz CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${_fuzz})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sgv_cli)
  target_include_directories(${name} PRIVATE ${GEMMI_INCLUDE_DIR} ${PEGTL_INCLUDE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
