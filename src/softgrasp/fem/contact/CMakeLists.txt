# fem/contact: rigid bodies (plane, sphere, cylinder), the condensed and Newton contact solvers,
# contact patches, force sweeps, Hertz references and VTU output. Uses mesh, material, linalg.
target_sources(softgrasp PRIVATE
  force_sweep.cpp
  hertz.cpp
  newton_contact.cpp
  newton_surface_contact.cpp
  plane_contact.cpp
  rigid_surface.cpp
  surface_contact.cpp
  vtu_writer.cpp)
