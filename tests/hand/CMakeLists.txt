softgrasp_add_test(test_hand
  dlr_hand_test.cpp
  hand_test.cpp
  joint_test.cpp
  soft_pad_test.cpp)

softgrasp_add_test(test_hand_io
  graspit_test.cpp
  inventor_test.cpp
  urdf_test.cpp)
target_link_libraries(test_hand_io PRIVATE softgrasp_io)
