# fem/tissue: the human thumb models, surface capping, the tissue press experiment, its pressure
# profile and the modulus fit. Uses everything below it in fem/.
target_sources(softgrasp PRIVATE
  modulus_fit.cpp
  pressure_profile.cpp
  surface_capping.cpp
  thumb.cpp
  tissue_press.cpp)
