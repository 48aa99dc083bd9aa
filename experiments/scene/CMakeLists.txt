# Scene reading and validation alone (no HDF5), so the scene-parser fuzzer can link it;
# it links the variants for the scene sections they declare (core/scene_section.h).
add_library(wake_scene STATIC json_reader.cpp scene_loader.cpp)
target_include_directories(wake_scene PUBLIC ${CMAKE_SOURCE_DIR}/experiments)
target_compile_definitions(wake_scene PRIVATE WAKE_BUNNY_MESH="${WAKE_BUNNY_MESH}")
target_link_libraries(wake_scene PUBLIC wake_core wake_mesh wake_variants nlohmann_json::nlohmann_json)
wake_set_warnings(wake_scene)
