add_executable(inbetween inbetween/main.cpp inbetween/cli.cpp)
target_link_libraries(inbetween PRIVATE ib_app CLI11::CLI11)
set_target_properties(inbetween PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS inbetween RUNTIME DESTINATION bin)

add_executable(roughgen roughgen/main.cpp)
target_link_libraries(roughgen PRIVATE ib_io CLI11::CLI11)
set_target_properties(roughgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The benchmark (docs/performance.md); not run by the tests.
add_executable(inbetween_bench bench/main.cpp bench/process_bench.cpp)
target_link_libraries(inbetween_bench PRIVATE ib_app CLI11::CLI11)
target_compile_definitions(inbetween_bench PRIVATE INBETWEEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(inbetween_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
