#include "rodyn/io/propeller_description.hpp"

#include <cmath>
#include <filesystem>

#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double positive(const ConfigNode& n) {
  const double x = n.as_double();
  if (!(x > 0.0)) n.fail("expected a positive number, got " + n.as_string());
  return x;
}

std::vector<double> list(const ConfigNode& n, double scale = 1.0) {
  const Eigen::VectorXd v = n.as_vector();
  std::vector<double> out(static_cast<std::size_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) out[static_cast<std::size_t>(i)] = scale * v[i];
  return out;
}

}  // namespace

PropellerDescription parse_propeller(const ConfigNode& r, const std::string& source) {
  if (!r.is_map()) r.fail("a propeller description is a map (radius, blades, blade, airfoil)");
  r.check_keys({"name", "description", "radius", "hub_radius", "blades", "blade", "airfoil", "bemt",
                "air_density"});
  PropellerDescription d;
  d.name = r.get("name", std::filesystem::path(source).stem().string());
  const double R = positive(r.at("radius"));
  const double r_hub = r.get("hub_radius", 0.1 * R);
  if (!(r_hub >= 0.0 && r_hub < R)) r.at("hub_radius").fail("expected 0 <= hub_radius < radius");
  const int B = r.at("blades").as_int();
  if (B < 1) r.at("blades").fail("expected at least one blade");
  const ConfigNode& b = r.at("blade");
  b.check_keys({"chord", "twist_deg", "stations"});
  try {
    if (b.has("stations")) {
      const ConfigNode& s = b.at("stations");
      s.check_keys({"r", "chord", "twist_deg"});
      d.geometry.R = R;
      d.geometry.r_hub = r_hub;
      d.geometry.B = B;
      d.geometry.r = list(s.at("r"));
      d.geometry.chord = list(s.at("chord"));
      d.geometry.twist = list(s.at("twist_deg"), kDeg);
      if (d.geometry.chord.size() != d.geometry.r.size() ||
          d.geometry.twist.size() != d.geometry.r.size())
        s.fail("r, chord and twist_deg must have the same length");
      // validate through a solve-free check: bemt_solve validates; do it once here
      (void)bemt_solve(d.geometry, d.airfoil, 100.0, 0.0, BemtOptions{2, false, 1e-6, 50});
    } else {
      const Eigen::VectorXd c = b.at("chord").as_vector(2, "root, tip");
      const Eigen::VectorXd t = b.at("twist_deg").as_vector(2, "root, tip");
      d.geometry = linear_blade(R, r_hub, B, c[0], c[1], t[0] * kDeg, t[1] * kDeg);
    }
  } catch (const DomainError& e) {
    b.fail(e.what());
  }
  const ConfigNode af = r["airfoil"];
  af.check_keys({"lift_slope", "alpha0_deg", "cd0", "cd2", "alpha_dmin_deg", "alpha_stall_deg",
                 "stall"});
  Airfoil& a = d.airfoil;
  if (af.has("lift_slope")) a.lift_slope = positive(af.at("lift_slope"));
  a.alpha0 = af.get("alpha0_deg", a.alpha0 / kDeg) * kDeg;
  a.cd0 = af.get("cd0", a.cd0);
  a.cd2 = af.get("cd2", a.cd2);
  if (a.cd0 < 0.0 || a.cd2 < 0.0) af.fail("cd0 and cd2 must be >= 0");
  a.alpha_dmin = af.get("alpha_dmin_deg", a.alpha_dmin / kDeg) * kDeg;
  if (af.has("alpha_stall_deg")) a.alpha_stall = positive(af.at("alpha_stall_deg")) * kDeg;
  const std::string stall = af.get("stall", "saturate");
  if (stall == "saturate") a.stall = StallModel::Saturate;
  else if (stall == "flat_plate") a.stall = StallModel::FlatPlate;
  else if (stall == "none") a.stall = StallModel::None;
  else af.at("stall").fail("expected saturate, flat_plate or none, got '" + stall + "'");
  const ConfigNode o = r["bemt"];
  o.check_keys({"n_annuli", "tip_loss"});
  d.options.n_annuli = o.get("n_annuli", d.options.n_annuli);
  if (d.options.n_annuli < 1) o.at("n_annuli").fail("expected an integer >= 1");
  d.options.tip_loss = o.get("tip_loss", d.options.tip_loss);
  if (r.has("air_density")) d.air_density = positive(r.at("air_density"));
  return d;
}

PropellerDescription load_propeller(const std::string& path) {
  return parse_propeller(load_yaml(path), path);
}

}  // namespace rodyn
