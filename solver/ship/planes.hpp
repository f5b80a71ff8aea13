#pragma once
// Stations as 2-D planes fixed in space along the track (seed 000 section 2.1; method notes
// section 6). The translating frame moves with the ship's mean forward speed U; a plane fixed in
// the water sits at chi_k - U t in it. A plane is born a margin ahead of the bow, sees the section
// of the hull that passes through it, keeps its flow after the stern has passed and is retired a
// margin behind the stern, so only planes near the hull are active and the cost does not grow with
// the distance run. At U = 0 the planes simply sit along the hull.
#include <optional>
#include <vector>

#include "solver/geometry/mesh.hpp"
#include "solver/geometry/slicing.hpp"
#include "solver/ship/equation_of_motion.hpp"

namespace ssfsrvm {
class CheckpointWriter;
class CheckpointReader;
}  // namespace ssfsrvm

namespace ssfsrvm::ship {

// Where the body is: the 4-DOF displacements (sway, heave, roll, pitch) about the body centre O^,
// added to the hull's calm-water position (draft, with O^ given in the hull frame).
struct BodyPose {
  geometry::Vec3 centre = geometry::Vec3::Zero();  // O^ in the hull frame, m
  double draft = 0;                                // calm-water draft at O^'s x, m
  Eigen::Vector4d motion = Eigen::Vector4d::Zero();  // sway, heave, roll, pitch

  // Hull point -> translating frame (x forward from O^, y port, z up from the calm surface).
  geometry::Vec3 toTranslating(const geometry::Vec3& hull_point) const;
};

geometry::TriMesh toTranslating(const geometry::TriMesh& hull, const BodyPose& pose);

struct PlaneSpec {
  double spacing = 0;        // m, distance between planes (Delta L)
  double margin_ahead = 0;   // m, planes are born this far ahead of the bow
  double margin_behind = 0;  // m, and retired this far behind the stern
};

struct Plane {
  long id = 0;           // k: the plane's position in the water is chi_k = k * spacing
  double x = 0;          // m, its position in the translating frame now: chi_k - U t
  double width = 0;      // m, strip width (Delta L)
  std::vector<geometry::Contour> loops;  // the section cut now (empty ahead of the bow / behind the stern)
};

class TrackPlanes {
public:
  // hull_x_min / hull_x_max: the hull's extent along x in the translating frame (about O^).
  TrackPlanes(PlaneSpec spec, double hull_x_min, double hull_x_max, double speed);

  // Advances to time t: retires planes that fell behind, gives birth to those now ahead in range.
  // Returns the ids born and retired by this call.
  struct Change {
    std::vector<long> born, retired;
  };
  Change advance(double t);

  // Cuts every active plane through the hull at the given pose.
  void cut(const geometry::TriMesh& hull, const BodyPose& pose);

  const std::vector<Plane>& active() const { return planes_; }
  double speed() const { return speed_; }

  // Checkpoints: the time and the active planes (restore onto a TrackPlanes made with the same spec).
  void save(CheckpointWriter& w) const;
  void restore(CheckpointReader& r);

private:
  PlaneSpec spec_;
  double lo_, hi_, speed_;
  double t_ = 0;
  std::vector<Plane> planes_;
};

}  // namespace ssfsrvm::ship
