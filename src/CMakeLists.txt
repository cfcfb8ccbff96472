# src/rig: core data and algorithms (C++17, GLM; the solving schemes add header-only Eigen and
# Embree's ray casts, neither of which the rest of the core sees).
add_library(rigscope_rig STATIC
  rig/bone_attachment.cpp
  rig/candidates.cpp
  rig/cotangent_laplacian.cpp
  rig/clip.cpp
  rig/deforming.cpp
  rig/demo_rig.cpp
  rig/diagnostics.cpp
  rig/dual_quaternion.cpp
  rig/euler.cpp
  rig/facing.cpp
  rig/influence_prune.cpp
  rig/key_timelines.cpp
  rig/linear_bake.cpp
  rig/mesh.cpp
  rig/nearest_joints.cpp
  rig/nearest_segments.cpp
  rig/packed_weights.cpp
  rig/parallel_for.cpp
  rig/plural.cpp
  rig/pose.cpp
  rig/ray_occlusion.cpp
  rig/rig.cpp
  rig/rig_checks.cpp
  rig/rig_codec.cpp
  rig/sampler.cpp
  rig/sampling_lanes.cpp
  rig/synthetic_rig.cpp
  rig/scheme_heat.cpp
  rig/scheme_nearest.cpp
  rig/scheme_segment.cpp
  rig/scheme_two_bone.cpp
  rig/scheme_voxel.cpp
  rig/schemes.cpp
  rig/skeleton.cpp
  rig/skinning.cpp
  rig/skinning_avx512.cpp
  rig/skinning_gap.cpp
  rig/skinning_methods.cpp
  rig/skinning_palette.cpp
  rig/skinning_dual_quaternion.cpp
  rig/texture.cpp
  rig/transform.cpp
  rig/voxel_geodesic.cpp
  rig/voxel_grid.cpp
  rig/voxel_shells.cpp
  rig/voxel_smoothing.cpp
  rig/weight_stats.cpp
  rig/weight_compare.cpp
  rig/weights.cpp
  rig/weld.cpp)
target_include_directories(rigscope_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rigscope_rig PUBLIC glm::glm Threads::Threads PRIVATE Eigen3::Eigen embree rigscope_warnings)

# stb (Debian's libstb): io decodes textures with stb_image, render writes PNGs with stb_image_write.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# src/io: the only code that includes Assimp.
add_library(rigscope_io STATIC
  io/caching_io.cpp
  io/clip_convert.cpp
  io/collada_repair.cpp
  io/export.cpp
  io/export_names.cpp
  io/fbx_records.cpp
  io/fbx_repair.cpp
  io/gltf_bytes.cpp
  io/gltf_interpolation.cpp
  io/gltf_samplers.cpp
  io/import_settings.cpp
  io/load.cpp
  io/memory_output_io.cpp
  io/mesh_convert.cpp
  io/scene_convert.cpp
  io/skeleton_convert.cpp
  io/texture_convert.cpp
  io/texture_decode.cpp)
target_link_libraries(rigscope_io PUBLIC rigscope_rig PRIVATE assimp::assimp nlohmann_json::nlohmann_json
  PkgConfig::STB rigscope_warnings)

# The SIMD scheme search must round exactly like its scalar reference: GCC would otherwise fuse
# the multiply-adds in the AVX-512 kernel (FMA is available there) and not in the scalar loop.
set_source_files_properties(rig/nearest_joints.cpp rig/nearest_segments.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The per-frame loops: -O3 unrolls and inlines their short fixed-count SIMD loops.
set_source_files_properties(rig/skinning.cpp rig/skinning_avx512.cpp rig/skinning_dual_quaternion.cpp rig/pose.cpp
  rig/sampling_lanes.cpp rig/key_timelines.cpp PROPERTIES COMPILE_OPTIONS -O3)

# src/render: OpenGL 3.3 drawing (knows rig/, never ImGui).
add_library(rigscope_render STATIC
  render/bounds.cpp
  render/flat_geometry.cpp
  render/gl_program.cpp
  render/gpu_buffers.cpp
  render/gpu_mesh.cpp
  render/gpu_texture.cpp
  render/offscreen.cpp
  render/orbit_camera.cpp
  render/picking.cpp
  render/region_colors.cpp
  render/rotate_gizmo.cpp
  render/scene_renderer.cpp
  render/shader_source.cpp
  render/vertex_colors.cpp
  render/view_mode_colors.cpp
  render/view_modes.cpp)
target_link_libraries(rigscope_render PUBLIC rigscope_rig glad PRIVATE PkgConfig::STB rigscope_warnings)
target_compile_definitions(rigscope_render PRIVATE RIGSCOPE_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")

# The shaders are read at run time from "shaders" next to the executable: keep a copy there.
file(GLOB rigscope_shader_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
  ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(rigscope_shader_copies "")
foreach(shader IN LISTS rigscope_shader_files)
  get_filename_component(name ${shader} NAME)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shaders/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${shader} ${CMAKE_CURRENT_BINARY_DIR}/shaders/${name}
    DEPENDS ${shader} VERBATIM)
  list(APPEND rigscope_shader_copies ${CMAKE_CURRENT_BINARY_DIR}/shaders/${name})
endforeach()
add_custom_target(rigscope_shaders ALL DEPENDS ${rigscope_shader_copies})

# src/session: the GL-free editor model (rig session, editor state, playback, the loaders and the
# import isolation, the inspect report, camera views, picking, size limits). Knows rig/, io/ and
# render/'s GL-free parts; never ImGui, GLFW or the command line.
add_library(rigscope_session STATIC
  session/async_loader.cpp
  session/camera_view.cpp
  session/editor_state.cpp
  session/inspect_report.cpp
  session/isolated_load.cpp
  session/joint_rows.cpp
  session/missing_parts.cpp
  session/playback.cpp
  session/rig_session.cpp
  session/rig_source.cpp
  session/size_limits.cpp
  session/vertex_pick.cpp
  session/weight_cache.cpp
  session/weight_job.cpp
  session/weight_set.cpp)
target_link_libraries(rigscope_session PUBLIC rigscope_io rigscope_render Threads::Threads PRIVATE rigscope_warnings)
target_compile_definitions(rigscope_session PRIVATE RIGSCOPE_IMPORT_HELPER_BUILD_PATH="$<TARGET_FILE:rigscope-import>")

# The import helper: the process that reads files. From the session library it needs only the
# import isolation (a static library lends only the objects used), so it links no GL or ImGui.
add_executable(rigscope-import app/import_helper_main.cpp)
target_link_libraries(rigscope-import PRIVATE rigscope_session rigscope_warnings)

# src/ui: ImGui panels, one per file (knows the session, never GL).
add_library(rigscope_ui STATIC
  ui/file_panel.cpp
  ui/frame_readout.cpp
  ui/help_panel.cpp
  ui/hover_tooltip.cpp
  ui/elide_text.cpp
  ui/layout.cpp
  ui/pose_controls.cpp
  ui/legend_panel.cpp
  ui/joint_inspector_panel.cpp
  ui/joint_plot.cpp
  ui/scene_panel.cpp
  ui/scene_text.cpp
  ui/skeleton_panel.cpp
  ui/timeline_panel.cpp
  ui/vertex_inspector_panel.cpp
  ui/view_panel.cpp
  ui/weights_panel.cpp
  ui/wrap_text.cpp)
target_link_libraries(rigscope_ui PUBLIC rigscope_session imgui_backends PRIVATE rigscope_warnings)

# src/app: the command line, the editor loop, the GL context and the output writer: the top.
add_library(rigscope_app STATIC
  app/atomic_file.cpp
  app/editor.cpp
  app/editor_report.cpp
  app/export_command.cpp
  app/export_file.cpp
  app/gl_context.cpp
  app/input_queue.cpp
  app/input_script.cpp
  app/inspect_command.cpp
  app/output_file.cpp
  app/pose_file.cpp
  app/progress_line.cpp
  app/render_command.cpp
  app/rig_json.cpp
  app/shortcuts.cpp
  app/temp_files.cpp
  app/weights_command.cpp
  app/compare_command.cpp)
target_link_libraries(rigscope_app PUBLIC rigscope_ui nlohmann_json::nlohmann_json glfw Threads::Threads
  PRIVATE rigscope_warnings)

add_executable(rigscope app/main.cpp)
add_dependencies(rigscope rigscope-import)
target_link_libraries(rigscope PRIVATE rigscope_app CLI11::CLI11 rigscope_warnings)
add_dependencies(rigscope rigscope_shaders)
