// Dynamics and their analytical derivatives. Results are fresh arrays (never views that the
// next call would overwrite).
#include "common.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/minverse.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/dynamics/rnea_derivatives.hpp"

namespace rodyn {
namespace py_bind {

void bind_dynamics(py::module_& m) {
  m.def(
      "rnea",
      [](const Model& md, Data& d, const Array& q, const Array& u, const Array& du) {
        return copy_out(rnea(md, d, vector_in(q, md.nq, "q"), vector_in(u, md.nv, "u"),
                             vector_in(du, md.nv, "du")));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("u"), py::arg("du"),
      "τ = M(q) u̇ + b(q, u) + g(q) (recursive Newton–Euler)");
  m.def(
      "crba",
      [](const Model& md, Data& d, const Array& q) {
        return copy_out(crba(md, d, vector_in(q, md.nq, "q")));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "M(q), both triangles");
  m.def(
      "aba",
      [](const Model& md, Data& d, const Array& q, const Array& u, const Array& tau) {
        return copy_out(aba(md, d, vector_in(q, md.nq, "q"), vector_in(u, md.nv, "u"),
                            vector_in(tau, md.nv, "tau")));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("u"), py::arg("tau"),
      "u̇ = M⁻¹ (τ − b − g) (articulated-body algorithm)");
  m.def(
      "nonlinear_effects",
      [](const Model& md, Data& d, const Array& q, const Array& u) {
        return copy_out(nonlinear_effects(md, d, vector_in(q, md.nq, "q"),
                                          vector_in(u, md.nv, "u")));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("u"), "b(q, u) + g(q)");
  m.def(
      "generalized_gravity",
      [](const Model& md, Data& d, const Array& q) {
        return copy_out(generalized_gravity(md, d, vector_in(q, md.nq, "q")));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "g(q)");
  m.def(
      "compute_minverse",
      [](const Model& md, Data& d, const Array& q) {
        return copy_out(compute_minverse(md, d, vector_in(q, md.nq, "q")));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "M(q)⁻¹");
  m.def(
      "rnea_derivatives",
      [](const Model& md, Data& d, const Array& q, const Array& u, const Array& du) {
        Eigen::MatrixXd dq, dv;
        compute_rnea_derivatives(md, d, vector_in(q, md.nq, "q"), vector_in(u, md.nv, "u"),
                                 vector_in(du, md.nv, "du"), dq, dv);
        return py::make_tuple(copy_out(dq), copy_out(dv));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("u"), py::arg("du"),
      "(∂τ/∂q, ∂τ/∂u) of rnea, rodyn's tangent convention (docs/conventions.md)");
  m.def(
      "aba_derivatives",
      [](const Model& md, Data& d, const Array& q, const Array& u, const Array& tau) {
        Eigen::MatrixXd dq, dv, dt;
        compute_aba_derivatives(md, d, vector_in(q, md.nq, "q"), vector_in(u, md.nv, "u"),
                                vector_in(tau, md.nv, "tau"), dq, dv, dt);
        return py::make_tuple(copy_out(dq), copy_out(dv), copy_out(dt));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("u"), py::arg("tau"),
      "(∂u̇/∂q, ∂u̇/∂u, ∂u̇/∂τ = M⁻¹) of aba");
}

}  // namespace py_bind
}  // namespace rodyn
