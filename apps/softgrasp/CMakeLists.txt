# The CLI sits on top of the library; parsing (JSON, command line) lives here, not in the core.
add_library(softgrasp_cli STATIC cli.cpp contact_command.cpp grasp_command.cpp option_parsing.cpp
            quality_command.cpp reproduce_command.cpp reproduce_svg.cpp staged_files.cpp
            svg_plot.cpp)
target_include_directories(softgrasp_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(softgrasp_cli
  PUBLIC softgrasp softgrasp_io
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt softgrasp_warnings)
target_compile_definitions(softgrasp_cli PRIVATE SOFTGRASP_VERSION="${PROJECT_VERSION}")

add_executable(softgrasp_app main.cpp)
set_target_properties(softgrasp_app PROPERTIES OUTPUT_NAME softgrasp
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(softgrasp_app PRIVATE softgrasp_cli softgrasp_warnings)
install(TARGETS softgrasp_app RUNTIME DESTINATION bin)
