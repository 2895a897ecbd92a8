# fem/friction: rotation friction of a solved patch, the limit surface and friction-coupled
# sliding (linear, Newton, curved). Uses contact and below.
target_sources(softgrasp PRIVATE
  friction.cpp
  friction_coupled.cpp
  friction_coupled_newton.cpp)
