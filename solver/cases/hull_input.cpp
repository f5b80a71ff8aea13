#include "solver/cases/hull_input.hpp"

namespace ssfsrvm::cases {

void declareHullSource(ParamTable& t, HullSource& h) {
  t.add("hull.file", &h.hull, "Hull mesh (STL, OBJ, PLY, ... and the same .gz); empty: the embedded default hull")
      .cli("--hull");
  t.add("hull.unit", &h.unit, "Length unit of the mesh").oneOf({"m", "cm", "mm", "ft", "in"}).cli("--unit");
  t.add("hull.scale", &h.scale, "Extra scale factor after the unit (e.g. a model scale ratio)")
      .range(1e-9, 1e9)
      .cli("--scale");
  t.add("hull.forward", &h.forward, "Mesh axis pointing to the bow")
      .oneOf({"+x", "-x", "+y", "-y", "+z", "-z"})
      .cli("--forward");
  t.add("hull.up", &h.up, "Mesh axis pointing up").oneOf({"+x", "-x", "+y", "-y", "+z", "-z"}).cli("--up");
  t.add("hull.offset", &h.offset, "Translation x,y,z after scaling, e.g. to put the baseline at z = 0", "m")
      .cli("--offset");
  t.add("hull.mirror", &h.mirror, "Mirror a half hull about y = 0").oneOf({"auto", "yes", "no"}).cli("--mirror");
  t.add("hull.no_bilge_keels", &h.no_bilge_keels, "Drop the bilge keels of the default hull").cli("--no-bilge-keels");
}

void declareStations(ParamTable& t, StationInput& s) {
  t.add("stations.count", &s.count, "Number of stations (strips of the hull)").range(1, 2000).cli("--stations");
  t.add("stations.spacing", &s.spacing, "Station spacing; cosine makes the strips narrower toward the ends")
      .oneOf({"uniform", "cosine"})
      .cli("--spacing");
}

void declareCondition(ParamTable& t, ConditionInput& c) {
  t.add("condition.draft", &c.draft, "Draft above the baseline at x_ref", "m").cli("--draft");
  t.add("condition.mass", &c.mass, "Mass: solve the equilibrium draft and trim instead of giving the draft", "kg")
      .range(0.0, std::nullopt)
      .cli("--mass");
  t.add("condition.lcg", &c.lcg, "x of the centre of gravity (hull frame); default: LCB", "m").cli("--lcg");
  t.add("condition.tcg", &c.tcg, "y of the centre of gravity (to port)", "m").cli("--tcg");
  t.add("condition.kg", &c.kg, "Height of the centre of gravity above the baseline", "m").cli("--kg");
  t.add("condition.heel", &c.heel_deg, "Heel, positive starboard down", "deg").range(-89.0, 89.0).cli("--heel");
  t.add("condition.trim", &c.trim_deg, "Trim, positive bow down", "deg").range(-45.0, 45.0).cli("--trim");
  t.add("condition.x_ref", &c.x_ref, "x about which the hull heels and trims, where the draft is measured", "m")
      .cli("--x-ref");
  t.add("fluid.rho", &c.rho, "Water density", "kg/m^3").range(1.0, 1e4).cli("--rho");
}

}  // namespace ssfsrvm::cases
