// BatchEvaluator: (N, k) arrays in, (N, ...) out, computed in C++ on the thread pool with the
// GIL released (the inputs are converted, and the outputs copied, while it is held).
#include <memory>

#include "common.hpp"
#include "rodyn/batch/batch_evaluator.hpp"

namespace rodyn {
namespace py_bind {

namespace {

// The three (N, ·) inputs of a state call, converted while the GIL is held.
struct States {
  RowMatrix q, u, x;
};
States states(const Model& md, const Array& Q, const Array& U, const Array& X, const char* x) {
  return {matrix_in(Q, md.nq, "Q"), matrix_in(U, md.nv, "U"), matrix_in(X, md.nv, x)};
}

}  // namespace

void bind_batch(py::module_& m) {
  using B = BatchEvaluator;
  py::class_<B>(m, "BatchEvaluator",
                "FK, Jacobians, RNEA, ABA, CRBA and derivatives over N states on a thread pool, "
                "bit-identical to the serial calls (docs/batch.md)")
      .def(py::init([](std::shared_ptr<Model> md, int threads) {
             return new B(SharedModel(md), threads);
           }),
           py::arg("model"), py::arg("threads") = 0)
      .def_property_readonly("threads", &B::threads)
      .def(
          "rnea",
          [](B& b, const Array& Q, const Array& U, const Array& dU) {
            const Model& md = b.model();
            const States s = states(md, Q, U, dU, "dU");
            RowMatrix out;
            {
              py::gil_scoped_release release;
              b.rnea(s.q, s.u, s.x, out);
            }
            return copy_rows(out);
          },
          py::arg("Q"), py::arg("U"), py::arg("dU"), "τ per row: (N, nv)")
      .def(
          "aba",
          [](B& b, const Array& Q, const Array& U, const Array& T) {
            const Model& md = b.model();
            const States s = states(md, Q, U, T, "tau");
            RowMatrix out;
            {
              py::gil_scoped_release release;
              b.aba(s.q, s.u, s.x, out);
            }
            return copy_rows(out);
          },
          py::arg("Q"), py::arg("U"), py::arg("tau"), "u̇ per row: (N, nv)")
      .def(
          "crba",
          [](B& b, const Array& Q) {
            const Model& md = b.model();
            const RowMatrix q = matrix_in(Q, md.nq, "Q");
            RowMatrix out;
            {
              py::gil_scoped_release release;
              b.crba(q, out);
            }
            return copy_out3(out, md.nv, md.nv);
          },
          py::arg("Q"), "M per row: (N, nv, nv)")
      .def(
          "rnea_derivatives",
          [](B& b, const Array& Q, const Array& U, const Array& dU) {
            const Model& md = b.model();
            const States s = states(md, Q, U, dU, "dU");
            RowMatrix dq, dv;
            {
              py::gil_scoped_release release;
              b.rnea_derivatives(s.q, s.u, s.x, dq, dv);
            }
            return py::make_tuple(copy_out3(dq, md.nv, md.nv), copy_out3(dv, md.nv, md.nv));
          },
          py::arg("Q"), py::arg("U"), py::arg("dU"), "(∂τ/∂q, ∂τ/∂u): (N, nv, nv) each")
      .def(
          "aba_derivatives",
          [](B& b, const Array& Q, const Array& U, const Array& T) {
            const Model& md = b.model();
            const States s = states(md, Q, U, T, "tau");
            RowMatrix dq, dv, dt;
            {
              py::gil_scoped_release release;
              b.aba_derivatives(s.q, s.u, s.x, dq, dv, dt);
            }
            return py::make_tuple(copy_out3(dq, md.nv, md.nv), copy_out3(dv, md.nv, md.nv),
                                  copy_out3(dt, md.nv, md.nv));
          },
          py::arg("Q"), py::arg("U"), py::arg("tau"), "(∂u̇/∂q, ∂u̇/∂u, M⁻¹): (N, nv, nv) each")
      .def(
          "forward_kinematics",
          [](B& b, const Array& Q, const std::vector<std::string>& frames) {
            const Model& md = b.model();
            const RowMatrix q = matrix_in(Q, md.nq, "Q");
            std::vector<int> ids;
            for (const std::string& f : frames) ids.push_back(md.frame_id(f));
            RowMatrix out;
            {
              py::gil_scoped_release release;
              b.forward_kinematics(q, ids, out);
            }
            return copy_out3(out, static_cast<Eigen::Index>(ids.size()), 12);
          },
          py::arg("Q"), py::arg("frames"), "(N, frames, 12): per frame p (3) then C row-major (9)");
}

}  // namespace py_bind
}  // namespace rodyn
