# The core library: Eigen is the only third-party type in its public headers.
add_library(softgrasp)
add_library(softgrasp::softgrasp ALIAS softgrasp)
target_include_directories(softgrasp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(softgrasp
  PUBLIC Eigen3::Eigen
  PRIVATE Qhull::qhull_r fmt::fmt softgrasp_warnings)

# Each module lists its own sources.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(contact)
add_subdirectory(wrench)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fem/CMakeLists.txt)
  add_subdirectory(fem)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/grasp/CMakeLists.txt)
  add_subdirectory(grasp)
endif()
foreach(module object hand)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
