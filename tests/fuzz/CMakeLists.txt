# The scene loader's libFuzzer target (configured with TETHER_FUZZ=ON and clang; see
# tests/RunFuzzer.cmake).
add_executable(fuzz_scene_loader SceneLoaderFuzz.cpp)
target_include_directories(fuzz_scene_loader PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_scene_loader PRIVATE tether_scene tether_warnings)
