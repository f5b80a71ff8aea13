// The embedded default hull: a closed, fair, floating frigate-like form with bilge keels.
#include <gtest/gtest.h>

#include "solver/geometry/default_hull.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/mesh_check.hpp"

using namespace ssfsrvm::geometry;

TEST(DefaultHull, ClosedManifoldAndFrigateLike) {
  const DefaultHull h = makeDefaultHull();
  const MeshReport r = checkMesh(h.mesh);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.degenerate_triangles, 0u);
  EXPECT_EQ(r.components, 1u);
  const Hydrostatics hs = computeHydrostatics(h.mesh, FloatingPosition{h.design_draft, 0, 0, 1.5});
  const double cb = hs.volume / (hs.waterline_length * hs.waterline_beam * h.design_draft);
  // A frigate-like block coefficient (DTMB 5415: 0.507) and a positive, modest GM.
  EXPECT_GT(cb, 0.45);
  EXPECT_LT(cb, 0.62);
  EXPECT_NEAR(hs.waterline_beam, h.parameters.beam, 1e-9);
  EXPECT_GT(hs.gm(h.kg), 0.02);
  EXPECT_LT(hs.gm(h.kg), 0.06);
  ASSERT_EQ(h.keels.size(), 1u);
  const BilgeKeel keel = layBilgeKeel(h.mesh, h.keels[0]);
  for (const auto& p : keel.root) {
    EXPECT_GT(p.z(), 0.0);               // above the keel line
    EXPECT_LT(p.z(), h.design_draft);    // under water
    EXPECT_GT(p.y(), 0.5 * 0.5 * h.parameters.beam);  // out at the bilge, not near the centre line
  }
}
