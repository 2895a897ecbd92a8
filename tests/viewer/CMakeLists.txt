# The browser viewer's commands (issue 5; the view document itself: tests/io/): `export-scene`,
# `view --html`, and the HTTP API of `softgrasp serve` against the real executable.
softgrasp_add_test(test_viewer view_cli_test.cpp)
target_link_libraries(test_viewer PRIVATE softgrasp_cli)
softgrasp_add_test(test_viewer_api serve_api_test.cpp)
target_link_libraries(test_viewer_api PRIVATE PkgConfig::CPPHTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(test_viewer_api PRIVATE
  SOFTGRASP_EXECUTABLE="$<TARGET_FILE:softgrasp_app>")
add_dependencies(test_viewer_api softgrasp_app)
