# fem/fingertip: the parametric robot fingertips (graded hemisphere, DLR-style pad). Uses mesh,
# material and contact (Hertz grading, the pad's contact site).
target_sources(softgrasp PRIVATE
  pad_fingertip.cpp
  sphere_fingertip.cpp)
