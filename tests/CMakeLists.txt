find_package(GTest REQUIRED)
include(GoogleTest)
# stb for the tests: images made with stb_image_write, read back with stb_image.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB_TESTS REQUIRED IMPORTED_TARGET stb)

# Where the read-only test models live: Debian's assimp-testmodels and the workspace's
# ../shared/models. Tests that need them skip with a message when they are absent.
set(RIGSCOPE_ASSIMP_MODELS /usr/share/assimp/models CACHE PATH "assimp-testmodels folder")
get_filename_component(default_shared_models ${PROJECT_SOURCE_DIR}/../shared/models ABSOLUTE)
set(RIGSCOPE_SHARED_MODELS ${default_shared_models} CACHE PATH "Extra test models (../shared/models)")

# rigscope_test(NAME SOURCES... LIBS ...): one GoogleTest executable registered test by test.
function(rigscope_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main rigscope_warnings)
  target_compile_definitions(${name} PRIVATE
    RIGSCOPE_ASSIMP_MODELS="${RIGSCOPE_ASSIMP_MODELS}"
    RIGSCOPE_SHARED_MODELS="${RIGSCOPE_SHARED_MODELS}"
    RIGSCOPE_TEST_ASSETS="${CMAKE_CURRENT_SOURCE_DIR}/assets"
    RIGSCOPE_EXE="$<TARGET_FILE:rigscope>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

rigscope_test(rig_tests
  SOURCES
    rig/clip_test.cpp
    rig/cotangent_laplacian_test.cpp
    rig/demo_rig_test.cpp
    rig/denormals_test.cpp
    rig/dual_quaternion_test.cpp
    rig/euler_test.cpp
    rig/facing_test.cpp
    rig/influence_prune_test.cpp
    rig/key_sharing_test.cpp
    rig/key_timelines_test.cpp
    rig/linear_bake_test.cpp
    rig/nearest_joints_test.cpp
    rig/nearest_segments_test.cpp
    rig/packed_weights_test.cpp
    rig/parallel_for_test.cpp
    rig/pose_alloc_test.cpp
    rig/plural_test.cpp
    rig/ray_occlusion_test.cpp
    rig/pose_test.cpp
    rig/rig_codec_test.cpp
    rig/sampler_test.cpp
    rig/sampling_lanes_test.cpp
    rig/mat4_product_test.cpp
    rig/scheme_heat_test.cpp
    rig/scheme_voxel_test.cpp
    rig/schemes_test.cpp
    rig/skeleton_test.cpp
    rig/skinning_dual_quaternion_test.cpp
    rig/skinning_methods_test.cpp
    rig/skinning_palette_test.cpp
    rig/skinning_test.cpp
    rig/synthetic_rig_test.cpp
    rig/texture_test.cpp
    rig/transform_test.cpp
    rig/weight_stats_test.cpp
    rig/weight_compare_test.cpp
    rig/weight_distance_test.cpp
    rig/weights_test.cpp
    rig/weld_test.cpp
  LIBS rigscope_rig)

rigscope_test(io_tests
  SOURCES
    io/assimp_reference.cpp
    io/bind_skinning_test.cpp
    io/collada_repair_test.cpp
    io/export_names_test.cpp
    io/export_round_trip_test.cpp
    io/export_test.cpp
    io/fbx_repair_test.cpp
    io/gltf_bytes_test.cpp
    io/gltf_interpolation_test.cpp
    io/degenerate_scene_test.cpp
    io/gltf_samplers_test.cpp
    io/key_sharing_models_test.cpp
    io/load_test.cpp
    io/reference_pose_test.cpp
    io/rig_compare.cpp
    io/schemes_on_models_test.cpp
    io/skinning_on_models_test.cpp
    io/test_models.cpp
    io/texture_convert_test.cpp
    io/texture_decode_test.cpp
    io/unit_scale_test.cpp
  LIBS rigscope_io assimp::assimp nlohmann_json::nlohmann_json PkgConfig::STB_TESTS)

rigscope_test(session_tests
  SOURCES
    session/camera_view_test.cpp
    session/editor_state_test.cpp
    session/inspect_report_test.cpp
    session/isolated_load_test.cpp
    session/joint_rows_test.cpp
    session/missing_parts_test.cpp
    session/playback_test.cpp
    session/rig_session_test.cpp
    session/size_limits_test.cpp
    session/vertex_pick_test.cpp
    session/weight_job_test.cpp
    io/test_models.cpp
  LIBS rigscope_session assimp::assimp)
add_dependencies(session_tests rigscope-import)

rigscope_test(ui_tests
  SOURCES
    ui/elide_text_test.cpp
    ui/joint_plot_test.cpp
    ui/layout_test.cpp
    ui/scene_text_test.cpp
    ui/wrap_text_test.cpp
  LIBS rigscope_ui)

rigscope_test(app_tests
  SOURCES
    app/atomic_file_test.cpp
    app/cli_test.cpp
    app/export_scheme_test.cpp
    app/input_queue_test.cpp
    app/input_script_test.cpp
    app/output_cli_test.cpp
    app/output_file_test.cpp
    app/pose_file_test.cpp
    app/rig_json_test.cpp
    app/shortcuts_test.cpp
    app/temp_files_test.cpp
    io/rig_compare.cpp
    io/test_models.cpp
    render/render_unit_test.cpp
    render/rotate_gizmo_test.cpp
    render/view_modes_test.cpp
  LIBS rigscope_app assimp::assimp)
add_dependencies(app_tests rigscope)

# The counting operator new/delete replacement pairs malloc with free on purpose; GCC 12 cannot
# see that the replaced operators are the ones in use.
set_source_files_properties(rig/pose_alloc_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-mismatched-new-delete)

# Render tests draw with the real executable under a virtual X server (Mesa llvmpipe). Each is
# one line: rigscope_render_test(Suite.Test) runs that GoogleTest case under xvfb-run.
find_program(RIGSCOPE_XVFB_RUN xvfb-run REQUIRED)
add_executable(render_tests render/render_test.cpp render/skinning_gpu_test.cpp render/texture_render_test.cpp)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(render_tests PRIVATE rigscope_app PkgConfig::STB_TESTS GTest::gtest GTest::gtest_main
  rigscope_warnings)
target_compile_definitions(render_tests PRIVATE RIGSCOPE_EXE="$<TARGET_FILE:rigscope>"
  RIGSCOPE_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/render/baselines"
  RIGSCOPE_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders"
  RIGSCOPE_ASSIMP_MODELS="${RIGSCOPE_ASSIMP_MODELS}"
  RIGSCOPE_SHARED_MODELS="${RIGSCOPE_SHARED_MODELS}")
add_dependencies(render_tests rigscope)

function(rigscope_render_test name)
  set_property(GLOBAL APPEND PROPERTY RIGSCOPE_RENDER_FILTERS ${name})
  string(REPLACE "/" "." test_name "render.${name}")
  add_test(NAME ${test_name}
    COMMAND ${RIGSCOPE_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:render_tests> --gtest_filter=${name})
  # One virtual X server at a time: xvfb-run -a races when two start together.
  set_tests_properties(${test_name} PROPERTIES TIMEOUT 180 RESOURCE_LOCK xvfb)
endfunction()

rigscope_render_test(RenderArm.HeatmapIsRedAtItsJointAndAbsentAtTheFarEnd)
rigscope_render_test(RenderArm.NearestAndTwoBoneDifferNearJointsAndAgreeFarAway)
rigscope_render_test(RenderArm.TheSelectionIsInFrontAndOtherBonesShowThroughWithXray)
rigscope_render_test(RenderArm.AnimatedFrameDiffersFromTheBindPose)
rigscope_render_test(RenderArm.SameRenderTwiceIsIdentical)
rigscope_render_test(RenderHeatmap.*)
rigscope_render_test(RenderPose.*)
rigscope_render_test(Views/RenderBaseline.*)
rigscope_render_test(RenderErrors.*)
rigscope_render_test(EditorErrors.*)
rigscope_render_test(EditorTables.*)
rigscope_render_test(EditorInput.*)
rigscope_render_test(EditorReadout.*)
rigscope_render_test(EditorIdle.*)
rigscope_render_test(EditorGizmo.*)
# The layout test opens 1600 x 1000 windows: a screen larger than that.
add_test(NAME render.EditorLayout.*
  COMMAND ${RIGSCOPE_XVFB_RUN} -a -s "-screen 0 1800x1200x24" $<TARGET_FILE:render_tests> --gtest_filter=EditorLayout.*)
set_tests_properties(render.EditorLayout.* PROPERTIES TIMEOUT 180 RESOURCE_LOCK xvfb)
add_test(NAME render.EditorJoint.*
  COMMAND ${RIGSCOPE_XVFB_RUN} -a -s "-screen 0 1800x1200x24" $<TARGET_FILE:render_tests> --gtest_filter=EditorJoint.*)
set_tests_properties(render.EditorJoint.* PROPERTIES TIMEOUT 180 RESOURCE_LOCK xvfb)
add_test(NAME render.EditorFit.*
  COMMAND ${RIGSCOPE_XVFB_RUN} -a -s "-screen 0 1800x1200x24" $<TARGET_FILE:render_tests> --gtest_filter=EditorFit.*)
set_tests_properties(render.EditorFit.* PROPERTIES TIMEOUT 300 RESOURCE_LOCK xvfb)
rigscope_render_test(EditorFiles.*)
rigscope_render_test(EditorSkeleton.*)
rigscope_render_test(RenderTentacle.ThreeHundredJointsSkinOnTheGpuWhereTheCpuSaysTheyGo)
rigscope_render_test(CesiumTexture.*)
rigscope_render_test(RenderFacing.*)
rigscope_render_test(RenderDifference.*)
rigscope_render_test(EditorWeights.*)
rigscope_render_test(EditorExport.*)
rigscope_render_test(SkinningGpu.*)
rigscope_render_test(RenderSkinning.*)
# The pose controls' buttons lie right of x = 1280 in a 1400-pixel window: a screen wider than it.
add_test(NAME render.EditorPose.*
  COMMAND ${RIGSCOPE_XVFB_RUN} -a -s "-screen 0 1800x1200x24" $<TARGET_FILE:render_tests> --gtest_filter=EditorPose.*)
set_tests_properties(render.EditorPose.* PROPERTIES TIMEOUT 180 RESOURCE_LOCK xvfb)
# Every test of render_tests runs under one of the entries above: a new suite that is not
# registered fails here instead of never running.
set_property(GLOBAL APPEND PROPERTY RIGSCOPE_RENDER_FILTERS EditorLayout.* EditorJoint.* EditorFit.* EditorPose.*)
get_property(render_filters GLOBAL PROPERTY RIGSCOPE_RENDER_FILTERS)
add_test(NAME render.every_test_registered
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/check_registered.sh $<TARGET_FILE:render_tests> ${render_filters})

# The editor opens every real model for a few frames and exits 0 (one line per model).
function(rigscope_editor_smoke name file)
  add_test(NAME editor.${name}
    COMMAND ${RIGSCOPE_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:rigscope> ${file} --frames=5 ${ARGN})
  set_tests_properties(editor.${name} PROPERTIES TIMEOUT 120 RESOURCE_LOCK xvfb
    ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/editor-config")
endfunction()

rigscope_editor_smoke(demo_arm demo:arm)
rigscope_editor_smoke(demo_mannequin demo:mannequin)
rigscope_editor_smoke(X_Testwuson ${RIGSCOPE_ASSIMP_MODELS}/X/Testwuson.X)
rigscope_editor_smoke(X_BCN_Epileptic ${RIGSCOPE_ASSIMP_MODELS}/X/BCN_Epileptic.X)
rigscope_editor_smoke(X_anim_test ${RIGSCOPE_ASSIMP_MODELS}/X/anim_test.x)
rigscope_editor_smoke(FBX_animation_with_skeleton ${RIGSCOPE_ASSIMP_MODELS}/FBX/animation_with_skeleton.fbx)
rigscope_editor_smoke(FBX_huesitos ${RIGSCOPE_ASSIMP_MODELS}/FBX/huesitos.fbx)
rigscope_editor_smoke(glTF2_simple_skin ${RIGSCOPE_ASSIMP_MODELS}/glTF2/simple_skin/simple_skin.gltf)
rigscope_editor_smoke(MD5_SimpleCube ${RIGSCOPE_ASSIMP_MODELS}/MD5/SimpleCube.md5mesh)
rigscope_editor_smoke(SMD_WusonSMD ${RIGSCOPE_ASSIMP_MODELS}/SMD/WusonSMD.smd)
# Files that lack a part still open (issue 5): a static mesh with a computed scheme, a skeleton
# without a mesh, a scene without nodes.
rigscope_editor_smoke(static_mesh_two_bone ${RIGSCOPE_ASSIMP_MODELS}/OBJ/box.obj --scheme=two-bone)
rigscope_editor_smoke(skeleton_only ${CMAKE_CURRENT_SOURCE_DIR}/assets/skeleton_only.gltf)
rigscope_editor_smoke(no_nodes ${RIGSCOPE_ASSIMP_MODELS}/glTF2/TestNoRootNode/SceneWithoutNodes.gltf)
if(EXISTS ${RIGSCOPE_SHARED_MODELS}/cesium_man.gltf)
  rigscope_editor_smoke(shared_cesium_man ${RIGSCOPE_SHARED_MODELS}/cesium_man.gltf)
  rigscope_editor_smoke(shared_rigged_simple ${RIGSCOPE_SHARED_MODELS}/rigged_simple.gltf)
  rigscope_editor_smoke(shared_interpolation_test ${RIGSCOPE_SHARED_MODELS}/interpolation_test.gltf)
endif()

# The whole editor frame, allocation-counted, under a virtual X server.
add_executable(editor_alloc_test app/editor_alloc_test.cpp)
target_include_directories(editor_alloc_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_options(editor_alloc_test PRIVATE -rdynamic)  # named frames in RIGSCOPE_ALLOC_TRACE stacks
target_link_libraries(editor_alloc_test PRIVATE rigscope_app GTest::gtest GTest::gtest_main rigscope_warnings)
set_source_files_properties(app/editor_alloc_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-mismatched-new-delete)
# The screen is larger than the editor's 1280x720 window so that the X pointer, which starts at
# the screen's centre, lies outside it: no hover tooltip can appear (and allocate its window the
# first time) in the middle of a count. -noreset: the test opens the editor three times, and an
# X server resets when its last client leaves, refusing the next connection for a moment.
add_test(NAME editor.allocation
  COMMAND ${RIGSCOPE_XVFB_RUN} -a -s "-noreset -screen 0 2800x1800x24" $<TARGET_FILE:editor_alloc_test>)
set_tests_properties(editor.allocation PROPERTIES TIMEOUT 180 RESOURCE_LOCK xvfb
  ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/editor-config")

# Issue 5's sweep: inspect and render every file of assimp-testmodels and ../shared/models, and a
# seeded mutation corpus (truncated and byte-flipped copies) of the skinned models of the core
# issue (the list of tests/io/test_models.cpp), each within 20 s, exit 0 or one line and exit 2;
# on those models and their mutants also inspect --solve (heat and voxel).
set(sweep_models "/usr/share/assimp/models")
foreach(m X/Testwuson.X X/BCN_Epileptic.X X/anim_test.x FBX/animation_with_skeleton.fbx FBX/huesitos.fbx
          glTF2/simple_skin/simple_skin.gltf MD5/SimpleCube.md5mesh SMD/WusonSMD.smd)
  list(APPEND sweep_mutate ${sweep_models}/${m})
endforeach()
list(APPEND sweep_mutate ${RIGSCOPE_SHARED_MODELS}/cesium_man.gltf ${RIGSCOPE_SHARED_MODELS}/rigged_simple.gltf)
add_test(NAME robustness.file_sweep
  COMMAND ${RIGSCOPE_XVFB_RUN} -a -s "-screen 0 1280x1024x24" /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/robustness/file_sweep.py --rigscope $<TARGET_FILE:rigscope>
    --work ${CMAKE_CURRENT_BINARY_DIR}/file-sweep --mutate ${sweep_mutate} -- ${sweep_models} ${RIGSCOPE_SHARED_MODELS})
set_tests_properties(robustness.file_sweep PROPERTIES TIMEOUT 1200 RESOURCE_LOCK xvfb PROCESSORS 2)
