target_sources(ssfsrvm_solver PRIVATE equation_of_motion.cpp planes.cpp)
