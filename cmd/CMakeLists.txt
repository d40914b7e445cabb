add_executable(inbetween inbetween/main.cpp inbetween/cli.cpp inbetween/event_log.cpp)
target_link_libraries(inbetween PRIVATE ib_app CLI11::CLI11)
set_target_properties(inbetween PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS inbetween RUNTIME DESTINATION bin)

# The man page, made from --help by help2man (Debian: help2man) when it is there.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/inbetween.1
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
            --name "inbetween rough 2D line animation (Chen et al., PG 2023)"
            --output ${CMAKE_BINARY_DIR}/inbetween.1 $<TARGET_FILE:inbetween>
    DEPENDS inbetween VERBATIM)
  add_custom_target(man_page ALL DEPENDS ${CMAKE_BINARY_DIR}/inbetween.1)
  install(FILES ${CMAKE_BINARY_DIR}/inbetween.1 DESTINATION share/man/man1)
else()
  message(STATUS "help2man not found: no man page")
endif()

add_executable(roughgen roughgen/main.cpp)
target_link_libraries(roughgen PRIVATE ib_io CLI11::CLI11)
set_target_properties(roughgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The benchmark (docs/performance.md); not run by the tests.
add_executable(inbetween_bench bench/main.cpp bench/process_bench.cpp bench/scaling_bench.cpp bench/workload.cpp)
target_link_libraries(inbetween_bench PRIVATE ib_app CLI11::CLI11)
target_compile_definitions(inbetween_bench PRIVATE INBETWEEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(inbetween_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
