#pragma once
// Stations spread over processes (MPI ranks, issue 11). Each process steps only the planes it owns;
// after every load evaluation `exchange` fills in the loads of the planes it does not own, so every
// process forms the sums of eq. (5) from the same numbers in the same (station) order and holds the
// same body state bit for bit. Ownership is fixed for a plane's life (its fluid state lives there),
// so it may depend only on the plane id (solver/parallel uses id % ranks).
#include <vector>

#include "solver/section/station_model.hpp"

namespace ssfsrvm::ship {

class StationShare {
public:
  virtual ~StationShare() = default;
  virtual bool owns(long plane_id) const = 0;
  // ids[i] and loads[i] in station order (aft to fore); loads of owned planes are filled on entry,
  // the others are zero. On return every entry holds its owner's loads.
  virtual void exchange(const std::vector<long>& ids, std::vector<section::SectionLoads>& loads) = 0;
  // After each step: true on every process when any asked to stop (a signal reaches the processes
  // at different times; stopping after the same step keeps their states and the summary together).
  virtual bool agreeStop(bool here) { return here; }
};

}  // namespace ssfsrvm::ship
