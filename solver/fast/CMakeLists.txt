# Fast 2-D vortex velocity summation: direct SIMD kernels, adaptive FMM, dispatcher.
find_package(OpenMP REQUIRED)
target_sources(ssfsrvm_solver PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/direct.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fmm.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/velocity.cpp
)
target_link_libraries(ssfsrvm_solver PUBLIC OpenMP::OpenMP_CXX)
