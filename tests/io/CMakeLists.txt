softgrasp_add_test(test_io text_file_test.cpp mesh_file_test.cpp scene_file_test.cpp)
target_link_libraries(test_io PRIVATE softgrasp_io)
