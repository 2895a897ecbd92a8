# fem/material: element technology and constitutive laws (linear elasticity, neo-Hookean, the
# locking-free ANP tet), per-tet material fields and stiffness assembly. Uses mesh.
target_sources(softgrasp PRIVATE
  averaged_nodal_pressure.cpp
  element_kind.cpp
  linear_elasticity.cpp
  material_field.cpp
  neo_hookean.cpp)
