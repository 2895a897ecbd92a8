# The CLI sits on top of the library; parsing (JSON, command line) lives here, not in the core.
add_library(softgrasp_cli STATIC cli.cpp contact_command.cpp grasp_command.cpp option_parsing.cpp
            quality_command.cpp reproduce_command.cpp reproduce_svg.cpp staged_files.cpp
            svg_plot.cpp export_scene_command.cpp view_command.cpp
            serve_command.cpp web_bundle.cpp web_bundle_data.cpp
            thumb_command.cpp reproduce_human.cpp reproduce_grid.cpp)
target_include_directories(softgrasp_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# `softgrasp serve`: cpp-httplib (Debian libcpp-httplib-dev, a compiled library found by pkg-config)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_package(Threads REQUIRED)
target_link_libraries(softgrasp_cli
  PUBLIC softgrasp softgrasp_io softgrasp_studies
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt softgrasp_warnings
          PkgConfig::CPPHTTPLIB Threads::Threads)

# The viewer's built page and script (web/dist, built by `npm run build` in web/ and committed)
# embedded in the executable (web_bundle_data.cpp, .incbin): the object depends on both files, so
# the build re-runs when they change. Without web/dist a placeholder page is embedded (in the build
# tree) and CMake re-configures once web/ changes.
set(SOFTGRASP_WEB_DIST "${PROJECT_SOURCE_DIR}/web/dist" CACHE PATH
    "folder with the built viewer: index.html and assets/viewer.js")
if(EXISTS "${SOFTGRASP_WEB_DIST}/index.html" AND EXISTS "${SOFTGRASP_WEB_DIST}/assets/viewer.js")
  set(web_index "${SOFTGRASP_WEB_DIST}/index.html")
  set(web_script "${SOFTGRASP_WEB_DIST}/assets/viewer.js")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${web_index}" "${web_script}")
else()
  message(WARNING "softgrasp: ${SOFTGRASP_WEB_DIST} has no index.html and assets/viewer.js; "
                  "`softgrasp serve` and `view --html` embed a placeholder page")
  set(web_index "${CMAKE_CURRENT_BINARY_DIR}/web_placeholder/index.html")
  set(web_script "${CMAKE_CURRENT_BINARY_DIR}/web_placeholder/viewer.js")
  file(WRITE "${web_index}" "<!doctype html><html><head><title>softgrasp viewer placeholder</title>\n"
       "<!--SOFTGRASP_DOCUMENT--></head><body><!--SOFTGRASP_BUNDLE-->\n"
       "<p>softgrasp viewer placeholder: web/dist was missing when softgrasp was built.</p></body></html>\n")
  file(WRITE "${web_script}" "(function () { /* softgrasp viewer placeholder */ })();\n")
  if(EXISTS "${PROJECT_SOURCE_DIR}/web")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/web")
  endif()
endif()
set_source_files_properties(web_bundle_data.cpp PROPERTIES
  COMPILE_DEFINITIONS "SOFTGRASP_WEB_INDEX_FILE=\"${web_index}\";SOFTGRASP_WEB_SCRIPT_FILE=\"${web_script}\""
  OBJECT_DEPENDS "${web_index};${web_script}")
target_compile_definitions(softgrasp_cli PRIVATE SOFTGRASP_VERSION="${PROJECT_VERSION}")
# the human fingerpad data file the reproduction report reads (reproduce_human.cpp)
set_source_files_properties(reproduce_human.cpp PROPERTIES COMPILE_DEFINITIONS
  "SOFTGRASP_HUMAN_DATA=\"${PROJECT_SOURCE_DIR}/data/human_fingerpad.json\"")
# the shared GraspIt! models the reproduction's sensitivity grid reads by default (the DLR link
# tip); a checkout without them reports the grid without that pad
set_source_files_properties(reproduce_command.cpp PROPERTIES COMPILE_DEFINITIONS
  "SOFTGRASP_SHARED_DIR=\"${SOFTGRASP_SHARED_DIR}\"")

add_executable(softgrasp_app main.cpp)
set_target_properties(softgrasp_app PROPERTIES OUTPUT_NAME softgrasp
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(softgrasp_app PRIVATE softgrasp_cli softgrasp_warnings)
install(TARGETS softgrasp_app RUNTIME DESTINATION bin)
