target_sources(softgrasp PRIVATE
  contact_wrench_set.cpp convex_hull.cpp grasp_matrix.cpp grasp_quality.cpp
  grasp_wrench_space.cpp)
