#pragma once
// The tank of the small-circle section checks (a 0.14 m circle in the NTNU flume's 0.78 m depth):
// the free surface refined near the body, beaches from 2.3 m. One definition for the tests and the
// benchmarks that step a station in it.
#include "solver/section/section_flow.hpp"

namespace ssfsrvm::test {

inline section::FlowSpec circleTank(int body_panels = 60) {
  section::FlowSpec f;
  f.domain.depth = 0.78;
  f.domain.half_length = 6.4;
  f.domain.body_panels = body_panels;
  f.domain.fs_dx = 0.078;
  f.domain.fs_dx_near = 0.01;
  f.domain.fs_growth = 1.15;
  f.domain.closure_dx_max = 0.2;
  f.beach = {2.3, 6.28};
  return f;
}

}  // namespace ssfsrvm::test
