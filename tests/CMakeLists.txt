find_package(Catch2 2 REQUIRED)
include(Catch)

# One test binary; the folders mirror lib/.
add_executable(inbetween_tests
  main.cpp
  geom/test_stroke.cpp geom/test_outline_centre_line.cpp geom/test_ink.cpp geom/test_affine.cpp geom/test_resample.cpp geom/test_bucket_grid.cpp geom/test_proximity.cpp geom/test_visibility.cpp
  io/test_json_value.cpp io/test_drawing_json.cpp io/test_drawing_outline.cpp io/test_svg_path.cpp
  io/test_svg_transform.cpp io/test_color_parse.cpp io/test_frite_reader.cpp core/test_number_format.cpp core/test_text.cpp core/test_job_pool.cpp core/test_parsed.cpp core/test_check.cpp core/test_diagnostics.cpp
  core/test_shared_library.cpp core/test_simd.cpp io/test_svg_reader.cpp io/test_atomic_file.cpp io/test_scap.cpp
  io/test_svg_length.cpp io/test_svg_shapes.cpp io/test_xml_error.cpp io/test_warp_json.cpp io/test_frame_info.cpp
  density/test_density_map.cpp density/test_density_engine.cpp
  synth/test_candidates.cpp synth/test_selection.cpp synth/test_naive_selection.cpp synth/test_part_selection.cpp
  synth/test_strategy.cpp synth/test_interval_layout.cpp synth/test_consensus.cpp synth/test_frame_preparation.cpp
  synth/test_ink_budget.cpp synth/test_frame_assembler.cpp synth/test_frame_diagnostics.cpp synth/test_frame_review.cpp synth/test_interval.cpp synth/test_synthesis_params.cpp synth/test_key_embedding.cpp
  warp/test_arap.cpp warp/test_lattice.cpp warp/test_spacing.cpp warp/test_registration.cpp warp/test_stroke_binding.cpp warp/test_motion_path.cpp
  metrics/test_density_error.cpp metrics/test_temporal_metrics.cpp metrics/test_interval_metrics.cpp metrics/test_stroke_matching.cpp metrics/test_plot.cpp
  app/test_scene.cpp app/test_parameter_table.cpp app/test_sequence.cpp app/test_frite.cpp app/test_layers.cpp app/test_samples.cpp app/test_evaluate.cpp app/test_fidelity.cpp app/test_farm.cpp app/test_limits.cpp app/test_tightness.cpp app/test_check.cpp app/test_review.cpp
  app/test_run_plan.cpp app/test_output_frame_queue.cpp app/test_key_candidates.cpp app/test_metrics_rows.cpp app/test_flipbook.cpp app/test_output_options.cpp app/test_frame_range.cpp app/test_frame_naming.cpp app/test_rerun_manifest.cpp)
target_include_directories(inbetween_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(inbetween_tests PRIVATE INBETWEEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   INBETWEEN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
target_link_libraries(inbetween_tests PRIVATE ib_app Catch2::Catch2)
if(INBETWEEN_WITH_GL)
  target_sources(inbetween_tests PRIVATE render/test_render.cpp render/test_image.cpp density/test_gl_density.cpp io/test_svg_conformance.cpp
                                         gl/test_context.cpp gl/test_program.cpp)
endif()
catch_discover_tests(inbetween_tests PROPERTIES SKIP_RETURN_CODE 77)

# The command line, run as a user would (exit codes, messages, no partial files).
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:inbetween> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_pipeline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/pipeline_test.sh $<TARGET_FILE:inbetween> ${PROJECT_SOURCE_DIR})
if(INBETWEEN_WITH_GL)  # the installed copy writes PNGs through its own module
  add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()
add_test(NAME cli_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_test.sh $<TARGET_FILE:inbetween> ${PROJECT_SOURCE_DIR})
# The flipbook and check report pages in headless Chromium (skipped without one);
# screenshots in build/report_test/.
add_test(NAME html_pages COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_test.sh $<TARGET_FILE:inbetween> ${PROJECT_SOURCE_DIR}
         ${CMAKE_BINARY_DIR}/report_test)
set_tests_properties(html_pages PROPERTIES SKIP_RETURN_CODE 77)

# The bad-input corpus (tests/data/bad): each case's exit code, one-line
# message and no files left behind; none over 10 s or 1 GiB.
add_test(NAME bad_inputs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/run_corpus.py
                                 $<TARGET_FILE:inbetween>)

# The JSON Schemas in docs/ accept the samples and what the binary writes.
add_test(NAME schemas COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/schema_test.py
                              $<TARGET_FILE:inbetween> ${PROJECT_SOURCE_DIR})

# Regression suite over the samples (label "regression"); see
# tests/regression/run_samples.py. INBETWEEN_UPDATE_GOLDENS=1 regenerates goldens.
add_test(NAME regression COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/run_samples.py
                                 $<TARGET_FILE:inbetween> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(regression PROPERTIES LABELS regression)

# The fuzz targets' checks (tests/fuzz) replayed on their seed corpora and
# committed regression inputs, with this compiler and without libFuzzer.
add_custom_target(fuzz_replays)  # every replay executable (tests/sanitizer/run.sh builds this)
foreach(target drawing_json scene lattice_json svg svg_path frite scap register scene_folder)
  add_executable(replay_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
  add_dependencies(fuzz_replays replay_${target})
  target_link_libraries(replay_${target} PRIVATE ib_app)
  add_test(NAME fuzz_replay_${target} COMMAND replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}
                                              ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target})
endforeach()

# Farm runs (docs/farm.md): every `plan` job and a few --frames ranges equal
# the whole run's files; then the same through a real single-node Slurm job
# array (skipped, with a message, where Slurm cannot start).
add_test(NAME farm_ranges COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/farm/ranges_test.sh $<TARGET_FILE:inbetween>
         ${PROJECT_SOURCE_DIR}/samples/05_multi_layer/scene.json ${PROJECT_SOURCE_DIR}/samples/02_style_change/scene.json
         ${PROJECT_SOURCE_DIR}/../shared/data/frite/floursack/animated.xml)
# Faults a farm meets: concurrent jobs in one folder, a killed job rerun, a
# rerun with other options; a full disk (a tmpfs; skipped where it cannot be mounted).
add_test(NAME farm_faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/farm/faults_test.sh $<TARGET_FILE:inbetween>
         ${PROJECT_SOURCE_DIR}/samples/01_style/key1.json ${PROJECT_SOURCE_DIR}/samples/01_style/key2.json
         ${PROJECT_SOURCE_DIR}/samples/07_table2_large/scene.json)
add_test(NAME farm_full_disk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/farm/full_disk_test.sh $<TARGET_FILE:inbetween>
         ${PROJECT_SOURCE_DIR}/samples/01_style/key1.json ${PROJECT_SOURCE_DIR}/samples/01_style/key2.json)
set_tests_properties(farm_full_disk PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME slurm_job_array COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/farm/slurm_test.sh $<TARGET_FILE:inbetween>
         ${PROJECT_SOURCE_DIR}/samples/05_multi_layer/scene.json)
set_tests_properties(slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
