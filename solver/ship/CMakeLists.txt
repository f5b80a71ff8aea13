target_sources(ssfsrvm_solver PRIVATE equation_of_motion.cpp planes.cpp ship_run.cpp quasi_static_station.cpp shallow_outer.cpp
  # The ship case (solver/cases/ship_case.*) lives with the cases but builds with the ship layer.
  ${CMAKE_CURRENT_SOURCE_DIR}/../cases/ship_case.cpp
  # Ensembles of seeded ship runs (solver/cases/ensemble_run.*).
  ${CMAKE_CURRENT_SOURCE_DIR}/../cases/ensemble_run.cpp
  # Checkpoints (solver/common/checkpoint.*): written by the driver and its stations.
  ${CMAKE_CURRENT_SOURCE_DIR}/../common/checkpoint.cpp)
