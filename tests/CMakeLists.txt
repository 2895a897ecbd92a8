include(GoogleTest)

# The shared test data (GraspIt! models, SOFTGRASP_SHARED_DIR of the top-level CMakeLists)
# beside the repository; tests that need it skip without it.

# softgrasp_add_test(NAME SOURCES...): one GoogleTest executable per module, discovered by CTest.
function(softgrasp_add_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE softgrasp GTest::gtest GTest::gtest_main softgrasp_warnings)
  target_compile_definitions(${name} PRIVATE
    SOFTGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOFTGRASP_SHARED_DIR="${SOFTGRASP_SHARED_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SOFTGRASP_BUILD_DIR=${PROJECT_BINARY_DIR}")
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(contact)
add_subdirectory(wrench)
add_subdirectory(cli)
add_subdirectory(architecture)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fem/CMakeLists.txt)
  add_subdirectory(fem)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/grasp/CMakeLists.txt)
  add_subdirectory(grasp)
endif()
foreach(module object hand io studies pipeline viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
