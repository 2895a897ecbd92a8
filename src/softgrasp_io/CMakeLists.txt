# softgrasp_io: readers of third-party file formats, on top of the core library. Its public
# headers (include/softgrasp/io/) use only the core's types; the parsers are private.
add_library(softgrasp_io text_file.cpp)
add_library(softgrasp::io ALIAS softgrasp_io)
target_link_libraries(softgrasp_io PUBLIC softgrasp PRIVATE fmt::fmt softgrasp_warnings)

# Each format family lists its own sources and dependencies.
foreach(part mesh robot scene)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
