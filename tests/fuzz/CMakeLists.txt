# libFuzzer harnesses (issue 12): clang only, with AddressSanitizer and
# UndefinedBehaviorSanitizer. Configured by scripts/fuzz.sh as
#   CXX=clang++ cmake -S . -B build-fuzz -DPILLOW_FUZZ=ON
# Each harness has seeds in corpus/<name>/ and, where the format has
# keywords, a dictionary <name>.dict.
set(PILLOW_FUZZ_HARNESSES fuzz_legacy_vtk fuzz_vtu fuzz_msh fuzz_check fuzz_node_file fuzz_cell_file fuzz_selection)
foreach(h ${PILLOW_FUZZ_HARNESSES})
  add_executable(${h} ${h}.cpp)
  target_include_directories(${h} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  pillow_use_front_ends(${h})
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
endforeach()
