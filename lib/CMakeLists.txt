# One static library per module; dependencies point one way:
# core <- geom <- {warp, density} <- synth <- metrics <- app; warp <- io <- app.
function(ib_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(ib_${name} STATIC ${M_SOURCES})
  target_include_directories(ib_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ib_${name} PUBLIC ${M_DEPS})
endfunction()

ib_module(core SOURCES core/error.cpp core/number_format.cpp core/text.cpp core/shared_library.cpp core/job_pool.cpp
  DEPS ${CMAKE_DL_LIBS} Threads::Threads)
ib_module(geom SOURCES geom/stroke.cpp geom/affine.cpp geom/resample.cpp geom/bucket_grid.cpp geom/proximity.cpp geom/ink.cpp geom/outline_centre_line.cpp geom/visibility.cpp DEPS ib_core glm::glm)
ib_module(warp SOURCES warp/warp.cpp warp/lattice.cpp warp/arap.cpp warp/spacing.cpp warp/motion_path.cpp warp/lattice_warp.cpp warp/registration.cpp
  DEPS ib_geom Eigen3::Eigen)
ib_module(io SOURCES
  io/text_file.cpp io/json_value.cpp io/color_parse.cpp
  io/drawing_json.cpp io/svg_path.cpp io/svg_transform.cpp io/svg_reader.cpp
  io/svg_writer.cpp io/atomic_file.cpp io/warp_json.cpp io/frite_reader.cpp io/scap.cpp io/drawing_file.cpp io/drawing_outline.cpp io/svg_length.cpp io/svg_shapes.cpp
  DEPS ib_warp nlohmann_json::nlohmann_json tinyxml2::tinyxml2 simdjson::simdjson)
ib_module(density SOURCES density/grid.cpp density/density_map.cpp density/density_engine.cpp DEPS ib_geom)
ib_module(synth SOURCES
  synth/candidates.cpp synth/synthesis_params.cpp synth/selection_rule.cpp synth/selection.cpp synth/naive_selection.cpp synth/part_selection.cpp synth/strategy.cpp synth/key_embedding.cpp
  synth/interval_layout.cpp synth/consensus.cpp synth/ink_budget.cpp synth/frame_preparation.cpp synth/frame_assembler.cpp
  synth/frame_diagnostics.cpp synth/frame_review.cpp synth/interval.cpp
  DEPS ib_density ib_warp)
ib_module(metrics SOURCES metrics/density_error.cpp metrics/stroke_matching.cpp metrics/temporal_metrics.cpp
  metrics/report.cpp metrics/plot.cpp metrics/interval_metrics.cpp DEPS ib_synth)
ib_module(app SOURCES app/scene.cpp app/scene_file.cpp app/parameter_table.cpp app/output_options.cpp app/frame_range.cpp app/frame_naming.cpp app/rerun_manifest.cpp app/limits.cpp app/scene_writer.cpp app/frite_scene.cpp app/run_plan.cpp app/key_candidates.cpp
  app/output_frame_queue.cpp app/run_request.cpp app/sequence.cpp app/outputs.cpp app/metrics_rows.cpp app/review.cpp app/evaluate.cpp app/farm.cpp app/auto_register.cpp app/check.cpp app/check_bounds.cpp app/check_report.cpp app/flipbook.cpp DEPS ib_metrics ib_io Threads::Threads)

# Optional: GL context (OSMesa and/or EGL), shaders, raster outputs.
if(INBETWEEN_WITH_GL)
  file(GLOB IB_SHADERS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
                       ${PROJECT_SOURCE_DIR}/shaders/*.comp)
  ib_embed_shaders(${CMAKE_CURRENT_BINARY_DIR}/generated/shaders.h ${IB_SHADERS})
  ib_module(gl SOURCES gl/context.cpp gl/program.cpp gl/render_target.cpp DEPS ib_core)
  target_include_directories(ib_gl PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
  # Headers only: OSMesa and EGL are opened when a context is made
  # (gl/context.cpp), so runs without GL do not load them.
  if(OSMESA_FOUND)
    target_include_directories(ib_gl PRIVATE ${OSMESA_INCLUDE_DIRS})
    target_compile_definitions(ib_gl PRIVATE IB_HAVE_OSMESA)
  endif()
  if(EGL_FOUND)
    target_include_directories(ib_gl PRIVATE ${EGL_INCLUDE_DIRS})
    target_compile_definitions(ib_gl PRIVATE IB_HAVE_EGL)
  endif()
  ib_module(density_gl SOURCES density/gl/gl_density.cpp DEPS ib_gl ib_density)
  ib_module(render SOURCES render/image.cpp render/image_codec.cpp render/stroke_renderer.cpp DEPS ib_gl ib_geom)
  # OpenImageIO only in a module opened at run time (render/image_codec.h),
  # beside the executables here and in lib/inbetween when installed.
  add_library(inbetween_oiio MODULE render/oiio_module.cpp render/image.cpp)
  target_include_directories(inbetween_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(inbetween_oiio PRIVATE PkgConfig::OIIO)
  set_target_properties(inbetween_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                                  CXX_VISIBILITY_PRESET hidden)
  target_compile_definitions(ib_render PRIVATE IB_MODULE_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(ib_render inbetween_oiio)
  install(TARGETS inbetween_oiio LIBRARY DESTINATION lib/inbetween)
  target_link_libraries(ib_app PUBLIC ib_render ib_density_gl)
  target_compile_definitions(ib_app PUBLIC INBETWEEN_HAVE_GL)
endif()
