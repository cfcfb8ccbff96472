# libFuzzer targets (issue 5): built in the sanitized tree (scripts/sanitized_tree.sh: clang-14,
# everything instrumented for AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage), so that the fuzzers see rig/ and io/ the way the sanitized test suite does.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RIGSCOPE_FUZZ needs clang (CXX=clang++-14)")
endif()
foreach(target fuzz_scene fuzz_import)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE rigscope_io assimp::assimp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
