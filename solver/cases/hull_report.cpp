#include "solver/cases/hull_report.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fmt/os.h>

#include "solver/common/error.hpp"

namespace ssfsrvm::cases {

using namespace geometry;

HullReport makeHullReport(const TriMesh& hull, const MeshReport& mesh_report, const std::vector<BilgeKeelSpec>& keels,
                          const HullReportOptions& options) {
  const HullCondition& c = options.condition;
  HullReport r;
  r.hull_name = hull.name;
  r.mesh = mesh_report;
  r.kg = c.kg;
  r.rho = c.rho;
  const Box3 box = hull.bounds();
  const HydrostaticModel model(hull);

  FloatingPosition pos;
  pos.x_ref = c.x_ref.value_or(0.5 * (box.lo.x() + box.hi.x()));
  pos.heel = c.heel;
  pos.trim = c.trim;
  if (c.draft && c.mass) throw InputError("--draft/--mass", "give the draft or the mass, not both");
  if (c.draft) {
    if (!(*c.draft > box.lo.z()))
      throw InputError(hull.name, fmt::format("at --draft {} m the hull does not reach below the waterline (its "
                                              "lowest point is at z = {:.4g} m)",
                                              *c.draft, box.lo.z()));
    pos.draft = *c.draft;
  } else if (c.mass) {
    if (!c.kg) throw InputError("--kg", "the equilibrium for a mass needs the height of G above the baseline");
    MassProperties m;
    m.mass = *c.mass;
    FloatingPosition upright = pos;
    upright.heel = upright.trim = 0;
    const double lcg =
        c.lcg ? *c.lcg : model.at([&] { upright.draft = draftForVolume(model, *c.mass / c.rho, upright); return upright; }())
                             .centre_of_buoyancy.x();
    m.centre_of_gravity = Vec3(lcg, c.tcg, *c.kg);
    pos = equilibrium(model, m, c.rho, upright);
  } else {
    throw InputError("--draft/--mass", "give the draft or the mass of the hull");
  }
  r.position = pos;
  r.hydrostatics = model.at(pos);
  if (c.kg) r.gm = r.hydrostatics.gm(*c.kg);
  if (!options.gz_heels.empty()) {
    if (!c.kg) throw InputError("--kg", "the GZ curve needs the height of G above the baseline");
    const double lcg = c.lcg.value_or(r.hydrostatics.centre_of_buoyancy.x());
    FloatingPosition upright = pos;
    upright.heel = 0;
    r.gz = gzCurve(model, r.hydrostatics.volume, Vec3(lcg, c.tcg, *c.kg), options.gz_heels, upright,
                   options.gz_free_trim);
  }
  if (options.table_drafts > 0) {
    const double t_max = std::min(box.hi.z(), 1.5 * (pos.draft - box.lo.z()) + box.lo.z());
    for (int k = 1; k <= options.table_drafts; ++k) {
      FloatingPosition p = pos;
      p.heel = p.trim = 0;
      p.draft = box.lo.z() + (t_max - box.lo.z()) * k / options.table_drafts;
      r.table.push_back(model.at(p));
    }
  }
  for (const auto& spec : keels) r.keels.push_back(layBilgeKeel(hull, spec));

  if (options.stations <= 0) return r;
  // Stations span the wetted length at this position.
  const double x0 = r.hydrostatics.centre_of_flotation_earth.x() - 0.5 * r.hydrostatics.waterline_length;
  const double xa = std::isfinite(x0) ? x0 : box.lo.x();
  const StationLayout layout =
      layStations(options.stations, xa, xa + r.hydrostatics.waterline_length, options.spacing);
  r.stations = sliceStations(hull, pos, layout);
  for (auto& st : r.stations) addBilgeKeels(st, r.keels, pos);
  return r;
}

HullReport makeDryReport(const TriMesh& hull, const MeshReport& mesh_report, int stations, Spacing spacing) {
  HullReport r;
  r.hull_name = hull.name;
  r.mesh = mesh_report;
  r.floating = false;
  const Box3 box = hull.bounds();
  r.position.x_ref = 0.5 * (box.lo.x() + box.hi.x());  // draft 0: the earth frame is the hull frame
  // Planes just inside the ends, so that the end stations cut the hull.
  const double inset = 1e-6 * box.size().x();
  r.stations = sliceStations(hull, r.position, layStations(stations, box.lo.x() + inset, box.hi.x() - inset, spacing));
  return r;
}

nlohmann::json hydrostaticsJson(const Hydrostatics& h, std::optional<double> kg, double rho) {
  const auto orNull = [](std::optional<double> v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  return {
      {"draft_m", h.position.draft},
      {"heel_deg", h.position.heel * 180 / M_PI},
      {"trim_deg", h.position.trim * 180 / M_PI},
      {"x_ref_m", h.position.x_ref},
      {"volume_m3", h.volume},
      {"displacement_kg", rho * h.volume},
      {"lcb_m", h.centre_of_buoyancy.x()},
      {"tcb_m", h.centre_of_buoyancy.y()},
      {"kb_m", h.kb},
      {"waterplane_area_m2", h.waterplane_area},
      {"lcf_m", h.centre_of_flotation.x()},
      {"bm_t_m", h.bm_transverse},
      {"bm_l_m", h.bm_longitudinal},
      {"km_t_m", h.km_transverse},
      {"km_l_m", h.km_longitudinal},
      {"kg_m", orNull(kg)},
      {"gm_m", kg ? nlohmann::json(h.gm(*kg)) : nlohmann::json(nullptr)},
      {"gm_l_m", kg ? nlohmann::json(h.gm_longitudinal(*kg)) : nlohmann::json(nullptr)},
      {"wetted_area_m2", h.wetted_area},
      {"waterline_length_m", h.waterline_length},
      {"waterline_beam_m", h.waterline_beam},
      {"open_edges_under_water", h.open_edges_under_water},
  };
}

nlohmann::json reportJson(const HullReport& r) {
  nlohmann::json j = hydrostaticsJson(r.hydrostatics, r.kg, r.rho);
  j["hull"] = r.hull_name;
  j["rho_kg_m3"] = r.rho;
  j["mesh"] = {{"vertices", r.mesh.vertices},
               {"triangles", r.mesh.triangles},
               {"boundary_edges", r.mesh.boundary_edges},
               {"non_manifold_edges", r.mesh.non_manifold_edges},
               {"mirrored", r.mesh.mirrored},
               {"warnings", r.mesh.warnings}};
  if (!r.gz.empty()) {
    auto& gz = j["gz"] = nlohmann::json::array();
    for (const auto& p : r.gz) gz.push_back({{"heel_deg", p.heel * 180 / M_PI}, {"gz_m", p.gz}});
  }
  auto& st = j["stations"] = nlohmann::json::array();
  for (const auto& s : r.stations)
    st.push_back({{"x_m", s.x}, {"width_m", s.width}, {"loops", s.loops.size()},
                  {"immersed_area_m2", s.areaBelowSurface()}});
  return j;
}

void writeHydrostaticTableCsv(const HullReport& r, const std::filesystem::path& file) {
  auto out = fmt::output_file(file.string());
  out.print("draft_m,volume_m3,displacement_kg,lcb_m,kb_m,waterplane_area_m2,lcf_m,bm_t_m,bm_l_m,km_t_m,km_l_m,"
            "wetted_area_m2,waterline_length_m,waterline_beam_m\n");
  for (const auto& h : r.table)
    out.print("{:.6g},{:.8g},{:.8g},{:.6g},{:.6g},{:.8g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.8g},{:.6g},{:.6g}\n",
              h.position.draft, h.volume, r.rho * h.volume, h.centre_of_buoyancy.x(), h.kb, h.waterplane_area,
              h.centre_of_flotation.x(), h.bm_transverse, h.bm_longitudinal, h.km_transverse, h.km_longitudinal,
              h.wetted_area, h.waterline_length, h.waterline_beam);
}

void writeGzCsv(const HullReport& r, const std::filesystem::path& file) {
  auto out = fmt::output_file(file.string());
  out.print("heel_deg,gz_m,draft_m,trim_deg\n");
  for (const auto& p : r.gz)
    out.print("{:.6g},{:.8g},{:.8g},{:.6g}\n", p.heel * 180 / M_PI, p.gz, p.position.draft,
              p.position.trim * 180 / M_PI);
}

void writeStationsCsv(const std::vector<Station>& stations, const std::filesystem::path& file) {
  auto out = fmt::output_file(file.string());
  out.print("station,x_m,width_m,loop,closed,point,y_m,z_m\n");
  for (std::size_t i = 0; i < stations.size(); ++i)
    for (std::size_t l = 0; l < stations[i].loops.size(); ++l) {
      const auto& loop = stations[i].loops[l];
      for (std::size_t k = 0; k < loop.points.size(); ++k)
        out.print("{},{:.8g},{:.8g},{},{},{},{:.8g},{:.8g}\n", i, stations[i].x, stations[i].width, l,
                  loop.closed ? 1 : 0, k, loop.points[k].x(), loop.points[k].y());
    }
}

}  // namespace ssfsrvm::cases
