add_executable(inbetween inbetween/main.cpp inbetween/cli.cpp)
target_link_libraries(inbetween PRIVATE ib_app CLI11::CLI11)
set_target_properties(inbetween PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS inbetween RUNTIME DESTINATION bin)

add_executable(roughgen roughgen/main.cpp)
target_link_libraries(roughgen PRIVATE ib_io CLI11::CLI11)
set_target_properties(roughgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
