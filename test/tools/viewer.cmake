# The viewer: its scene and drawing without LCM (unit tests), and the checker the
# integration test integration.viewer_replay runs on the viewer's pictures and video.
marblebot_test(viewer_test SOURCES viewer_scene_test.cc DEPS marblebot_viewer)

add_executable(viewer_check viewer_check.cc)
target_include_directories(viewer_check PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(viewer_check PRIVATE marblebot_viewer CLI11::CLI11)
set_target_properties(viewer_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
marblebot_warnings(viewer_check)
