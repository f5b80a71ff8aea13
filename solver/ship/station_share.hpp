#pragma once
// Stations spread over processes (MPI ranks, issue 11). Each process steps only the planes it owns;
// after every load evaluation `exchange` fills in the loads of the planes it does not own, so every
// process forms the sums of eq. (5) from the same numbers in the same (station) order and holds the
// same body state bit for bit. Ownership is fixed for a plane's life (its fluid state lives there),
// so it may depend only on the plane id.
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
};

}  // namespace ssfsrvm::ship
