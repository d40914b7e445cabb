# libFuzzer targets, one per reader (INBETWEEN_FUZZ=ON, with clang; see
# tests/fuzz/run.sh). The library is built with -fsanitize=fuzzer-no-link,
# address,undefined by the caller's CMAKE_CXX_FLAGS; the targets link libFuzzer.
foreach(target drawing_json scene lattice_json svg svg_path frite scap register scene_folder)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ib_app)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
