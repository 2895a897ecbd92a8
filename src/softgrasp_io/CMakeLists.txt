# softgrasp_io: readers of third-party file formats, on top of the core library. Its public
# headers (include/softgrasp/io/) use the core's types and, for the JSON field readers that the
# CLI and the Python module share, nlohmann::json; the other parsers are private.
add_library(softgrasp_io json_fields.cpp text_file.cpp)
add_library(softgrasp::io ALIAS softgrasp_io)
target_link_libraries(softgrasp_io PUBLIC softgrasp nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt softgrasp_warnings)

# Each format family lists its own sources and dependencies.
foreach(part mesh robot scene json view)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
