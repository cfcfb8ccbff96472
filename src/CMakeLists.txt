# src/rig: core data and algorithms (C++17 + GLM only).
add_library(rigscope_rig STATIC
  rig/clip.cpp
  rig/demo_rig.cpp
  rig/diagnostics.cpp
  rig/mesh.cpp
  rig/packed_weights.cpp
  rig/pose.cpp
  rig/rig.cpp
  rig/sampler.cpp
  rig/schemes.cpp
  rig/skeleton.cpp
  rig/skinning.cpp
  rig/transform.cpp
  rig/weight_stats.cpp
  rig/weights.cpp)
target_include_directories(rigscope_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rigscope_rig PUBLIC glm::glm PRIVATE rigscope_warnings)

# src/io: the only code that includes Assimp.
add_library(rigscope_io STATIC
  io/clip_convert.cpp
  io/gltf_bytes.cpp
  io/gltf_interpolation.cpp
  io/gltf_samplers.cpp
  io/load.cpp
  io/mesh_convert.cpp
  io/scene_convert.cpp
  io/skeleton_convert.cpp)
target_link_libraries(rigscope_io PUBLIC rigscope_rig PRIVATE assimp::assimp nlohmann_json::nlohmann_json rigscope_warnings)

# src/app: command line.
add_library(rigscope_app STATIC
  app/inspect_command.cpp
  app/inspect_report.cpp
  app/rig_json.cpp
  app/rig_source.cpp
  app/weights_command.cpp)
target_link_libraries(rigscope_app PUBLIC rigscope_io nlohmann_json::nlohmann_json PRIVATE rigscope_warnings)

add_executable(rigscope app/main.cpp)
target_link_libraries(rigscope PRIVATE rigscope_app CLI11::CLI11 rigscope_warnings)
