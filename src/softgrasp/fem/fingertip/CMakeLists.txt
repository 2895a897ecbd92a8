# fem/fingertip: the parametric robot fingertips (graded hemisphere, DLR-style pad, the round-ended
# GraspIt! DLR link tip, meshed by gmsh). Uses mesh,
# material and contact (Hertz grading, the pad's contact site).
target_sources(softgrasp PRIVATE
  capsule_fingertip.cpp
  pad_fingertip.cpp
  sphere_fingertip.cpp)
