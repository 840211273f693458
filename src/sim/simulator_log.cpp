// The log layout of Simulator::run (include/rodyn/sim/simulator.hpp, log_columns): one row
// per logged state k: t, q, u, τ, saturation flags, contact forces and penetrations, energy,
// work, the controller's diagnostics.
#include <cmath>
#include <string>
#include <limits>

#include "rodyn/sim/simulator.hpp"

namespace rodyn {

std::vector<std::string> Simulator::log_columns() {
  std::vector<std::string> cols{"t"};
  for (const std::string& n : plant_.model().configuration_names()) cols.push_back("q:" + n);
  const std::vector<std::string> vn = plant_.model().velocity_names();
  for (const std::string& n : vn) cols.push_back("u:" + n);
  for (const std::string& n : vn) cols.push_back("tau:" + n);
  if (options_.effort_limits)
    for (int k = 0; k < plant_.model().nv; ++k)
      if (std::isfinite(plant_.model().effort_limit[k])) cols.push_back("sat:" + vn[k]);
  for (const ContactForce& c : plant_.contacts()) {
    cols.push_back("F:" + c.name + ".x");
    cols.push_back("F:" + c.name + ".y");
    cols.push_back("F:" + c.name + ".z");
    cols.push_back("pen:" + c.name);
  }
  if (stepper_) {
    // rigid contacts: mean force over the step, gap, cone usage per pair; the step's solve
    for (const RigidContactPair& c : stepper_->pairs()) {
      cols.push_back("F:" + c.name + ".x");
      cols.push_back("F:" + c.name + ".y");
      cols.push_back("F:" + c.name + ".z");
      cols.push_back("gap:" + c.name);
      cols.push_back("cone:" + c.name);
    }
    for (const char* k : {"signorini", "complementarity", "cone_violation", "residual",
                          "iterations", "impacts", "active", "energy_removed"})
      cols.push_back(std::string("contact:") + k);
  }
  cols.push_back("energy");
  cols.push_back("work");
  // the controller's diagnostics: names once (set-up), values per row (no allocation)
  const std::vector<DiagnosticSpec> specs = diagnostic_specs();
  diag_values_.setConstant(static_cast<Eigen::Index>(specs.size()),
                           std::numeric_limits<double>::quiet_NaN());
  controller_.diagnostic_values(diag_values_);
  for (const DiagnosticSpec& d : specs) cols.push_back("ctrl:" + d.name);
  return cols;
}

void Simulator::fill_row(double* row) {
  int j = 0;
  row[j++] = t_;
  for (int k = 0; k < plant_.model().nq; ++k) row[j++] = q_[k];
  for (int k = 0; k < plant_.model().nv; ++k) row[j++] = u_[k];
  for (int k = 0; k < plant_.model().nv; ++k) row[j++] = tau_[k];
  if (options_.effort_limits)
    for (int k = 0; k < plant_.model().nv; ++k)
      if (std::isfinite(plant_.model().effort_limit[k])) row[j++] = saturated_[k] ? 1.0 : 0.0;
  for (const ContactForce& c : plant_.contacts()) {
    row[j++] = c.I_F.x();
    row[j++] = c.I_F.y();
    row[j++] = c.I_F.z();
    row[j++] = c.penetration;
  }
  if (stepper_) {
    for (const RigidContactPair& c : stepper_->pairs()) {
      row[j++] = c.I_F.x();
      row[j++] = c.I_F.y();
      row[j++] = c.I_F.z();
      row[j++] = c.gap;
      row[j++] = c.cone_usage;
    }
    const TimeStepReport& r = stepper_->report();
    row[j++] = r.accuracy.signorini;
    row[j++] = r.accuracy.complementarity;
    row[j++] = r.accuracy.cone_violation;
    row[j++] = r.accuracy.residual;
    row[j++] = r.accuracy.iterations;
    row[j++] = r.impacts;
    row[j++] = r.active;
    row[j++] = r.energy_removed;
  }
  row[j++] = std::isfinite(q_.sum() + u_.sum()) ? energy() : std::nan("");
  row[j++] = W_act_;
  controller_.diagnostic_values(diag_values_);
  for (Eigen::Index i = 0; i < diag_values_.size(); ++i) row[j++] = diag_values_[i];
}

}  // namespace rodyn
