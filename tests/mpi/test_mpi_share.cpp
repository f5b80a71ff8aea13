// MpiStationShare on its own, every rank running the same tests (mpirun -np 3 test_mpi_share):
// ownership by the non-negative remainder of the id, and the exchange giving every rank each
// plane's owner values in station order, for any split of the ids (negative, gaps, unsorted
// owners, a rank with no plane).
#include <gtest/gtest.h>

#include "solver/parallel/mpi_share.hpp"

using ssfsrvm::parallel::MpiStationShare;
using ssfsrvm::section::SectionLoads;

namespace {

// What plane `id` carries, distinct in every entry.
SectionLoads loadsOf(long id) {
  SectionLoads l;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) l.added_mass(a, b) = 1000.0 * static_cast<double>(id) + 10 * a + b + 0.125;
    l.rest(a) = -static_cast<double>(id) - 0.5 * a;
    l.viscous(a) = 1e-3 * static_cast<double>(id) + a;
  }
  return l;
}

}  // namespace

TEST(MpiStationShare, OwnershipIsTheNonNegativeRemainder) {
  MpiStationShare share;
  ASSERT_GE(share.size(), 2) << "run under mpirun -np 2 or more";
  for (long id = -7; id <= 7; ++id) {
    const long r = ((id % share.size()) + share.size()) % share.size();
    EXPECT_EQ(share.owns(id), r == share.rank()) << "plane " << id;
  }
}

TEST(MpiStationShare, ExchangeFillsEveryPlaneWithItsOwnersLoads) {
  MpiStationShare share;
  const std::vector<std::vector<long>> layouts = {
      {0, 1, 2, 3, 4, 5, 6, 7, 8, 9},  // zero speed
      {-4, -3, -2, -1, 0, 1, 2},       // track planes with negative ids
      {5, 6, 9, 13, 14},               // gaps
      {share.size()},                  // one plane: every other rank owns none
      {},                              // none
  };
  for (const auto& ids : layouts) {
    std::vector<SectionLoads> loads(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (share.owns(ids[i])) loads[i] = loadsOf(ids[i]);  // the others stay zero, as the driver leaves them
    share.exchange(ids, loads);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const SectionLoads e = loadsOf(ids[i]);
      EXPECT_EQ(loads[i].added_mass, e.added_mass) << "plane " << ids[i] << " on rank " << share.rank();
      EXPECT_EQ(loads[i].rest, e.rest) << "plane " << ids[i];
      EXPECT_EQ(loads[i].viscous, e.viscous) << "plane " << ids[i];
    }
  }
  EXPECT_EQ(share.stats().calls, static_cast<long>(layouts.size()));
  EXPECT_EQ(share.stats().bytes_last, 0.0);  // the last layout has no plane
}

TEST(MpiStationShare, AgreeStopIsTrueEverywhereWhenOneRankWantsIt) {
  MpiStationShare share;
  EXPECT_FALSE(share.agreeStop(false));
  for (int r = 0; r < share.size(); ++r) EXPECT_TRUE(share.agreeStop(share.rank() == r)) << "rank " << r << " asked";
  EXPECT_TRUE(share.agreeStop(true));
}

int main(int argc, char** argv) {
  ssfsrvm::parallel::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (ssfsrvm::parallel::worldRank() != 0) {  // one report: rank 0's (the others' failures still fail the run)
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int rc = RUN_ALL_TESTS();
  return ssfsrvm::parallel::MpiSession::finishTogether(rc);
}
