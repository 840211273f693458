// The `rodyn` Python module (docs/python.md).
#include "common.hpp"

PYBIND11_MODULE(_rodyn, m) {
  m.doc() = "rodyn: robot dynamics (kinematics, dynamics, derivatives, batches) from Python";
  rodyn::py_bind::bind_errors(m);
  rodyn::py_bind::bind_model(m);
  rodyn::py_bind::bind_dynamics(m);
  rodyn::py_bind::bind_batch(m);
  rodyn::py_bind::bind_sim(m);
}
