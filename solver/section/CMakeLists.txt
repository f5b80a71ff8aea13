target_sources(ssfsrvm_solver PRIVATE
  shapes2d.cpp
  domain.cpp
  cauchy_solver.cpp
  loads.cpp
  free_surface.cpp
  body_motion.cpp
  section_flow.cpp
  forced_motion.cpp
  mel_tank.cpp
)
