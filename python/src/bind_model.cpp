// Model, Data, configuration space, quaternion helpers and kinematics.
#include <memory>

#include "common.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"
#include "rodyn/model/urdf.hpp"

namespace rodyn {
namespace py_bind {

namespace {

ReferenceFrame reference(const std::string& r) {
  if (r == "world") return ReferenceFrame::World;
  if (r == "body") return ReferenceFrame::Body;
  throw DomainError("reference: expected 'world' or 'body', got '" + r + "'");
}

Vector4 quat_in(const Array& a, const char* what) { return vector_in(a, 4, what); }

}  // namespace

void bind_model(py::module_& m) {
  py::class_<Model, std::shared_ptr<Model>>(m, "Model",
                                            "A robot: kinematic tree, inertias, limits, frames")
      .def_readonly("nq", &Model::nq, "configuration size")
      .def_readonly("nv", &Model::nv, "velocity size (u)")
      .def_readonly("nbodies", &Model::nbodies, "bodies, the world (0) included")
      .def_readonly("floating_base", &Model::floating_base)
      .def_readonly("body_names", &Model::body_name)
      .def_readonly("joint_names", &Model::joint_name)
      .def_property_readonly("frame_names",
                             [](const Model& md) {
                               std::vector<std::string> n;
                               for (const Frame& f : md.frames) n.push_back(f.name);
                               return n;
                             })
      .def_property_readonly("velocity_names", &Model::velocity_names)
      .def_property_readonly("configuration_names", &Model::configuration_names)
      .def_property_readonly("warnings",
                             [](const Model& md) {
                               std::vector<std::string> w;
                               for (const ModelWarning& x : md.warnings) w.push_back(x.message);
                               return w;
                             })
      .def("frame_id", &Model::frame_id, py::arg("name"), "index of a frame (NameError if none)")
      .def("total_mass", &Model::total_mass, "Σ m_i of the moving bodies")
      .def("__repr__", [](const Model& md) {
        return "<rodyn.Model nq=" + std::to_string(md.nq) + " nv=" + std::to_string(md.nv) +
               (md.floating_base ? " floating base>" : " fixed base>");
      });

  m.def(
      "load_urdf",
      [](const std::string& path, bool floating_base) {
        return std::make_shared<Model>(load_urdf(path, floating_base ? RootJoint::FreeFlyer
                                                                     : RootJoint::Fixed));
      },
      py::arg("path"), py::arg("floating_base") = false,
      "Loads a URDF; floating_base=True adds a free-flyer root (q = [I_r; ξ wxyz; joints], "
      "u = [I_v; B_ω; joints]). Warnings in Model.warnings; typed errors (ParseError, ...)");

  py::class_<Data>(m, "Data",
                   "Workspace of the algorithms for one model (one per thread). Fields are "
                   "read-only views into it, live: the next call overwrites them")
      .def(py::init([](const Model& md) { return new Data(md); }), py::arg("model"),
           py::keep_alive<1, 2>())
      .def_property_readonly("tau",
                             [](py::object self) { return view(self.cast<Data&>().tau, self); })
      .def_property_readonly("du",
                             [](py::object self) { return view(self.cast<Data&>().du, self); })
      .def_property_readonly("nle",
                             [](py::object self) { return view(self.cast<Data&>().nle, self); })
      .def_property_readonly("M", [](py::object self) { return view(self.cast<Data&>().M, self); })
      .def_property_readonly("Minv",
                             [](py::object self) { return view(self.cast<Data&>().Minv, self); });

  // configuration space
  m.def(
      "neutral", [](const Model& md) { return copy_out(neutral(md)); }, py::arg("model"));
  m.def(
      "random_configuration",
      [](const Model& md, std::uint64_t seed) { return copy_out(random_configuration(md, seed)); },
      py::arg("model"), py::arg("seed") = 0);
  m.def(
      "integrate",
      [](const Model& md, const Array& q, const Array& u, double dt) {
        return copy_out(integrate(md, vector_in(q, md.nq, "q"), vector_in(u, md.nv, "u"), dt));
      },
      py::arg("model"), py::arg("q"), py::arg("u"), py::arg("dt") = 1.0,
      "q ⊕ u·dt: free-flyer I_r += I_v dt, ξ ← ξ ⊗ exp(B_ω dt)");
  m.def(
      "difference",
      [](const Model& md, const Array& q0, const Array& q1) {
        return copy_out(difference(md, vector_in(q0, md.nq, "q0"), vector_in(q1, md.nq, "q1")));
      },
      py::arg("model"), py::arg("q0"), py::arg("q1"), "q1 ⊖ q0");

  // quaternions: rodyn stores [w, x, y, z]; the names say which order goes in and out
  m.def(
      "wxyz_from_xyzw",
      [](const Array& q) {
        const Vector4 x = quat_in(q, "q (xyzw)");
        return copy_out(Eigen::VectorXd(Vector4(x[3], x[0], x[1], x[2])));
      },
      py::arg("q_xyzw"));
  m.def(
      "xyzw_from_wxyz",
      [](const Array& q) {
        const Vector4 x = quat_in(q, "q (wxyz)");
        return copy_out(Eigen::VectorXd(Vector4(x[1], x[2], x[3], x[0])));
      },
      py::arg("q_wxyz"));
  m.def(
      "rotation_from_wxyz",
      [](const Array& q) {
        const Vector4 x = quat_in(q, "q (wxyz)");
        if (!(x.norm() > 0.0)) throw DomainError("rotation_from_wxyz: zero quaternion");
        return copy_out(Eigen::MatrixXd(Quaternion(x).normalized().rotation_matrix()));
      },
      py::arg("q_wxyz"), "C(ξ) = (2w² − 1) I + 2 v vᵀ + 2 w [v]×, ξ = [w, x, y, z]");
  m.def(
      "wxyz_from_rotation",
      [](const Array& C) {
        if (C.ndim() != 2 || C.shape(0) != 3 || C.shape(1) != 3)
          throw SizeError("wxyz_from_rotation: expected a 3×3 array");
        const Matrix3 R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(C.data());
        return copy_out(Eigen::VectorXd(Quaternion::from_rotation_matrix(R).wxyz()));
      },
      py::arg("C"));

  // kinematics
  m.def(
      "forward_kinematics",
      [](const Model& md, Data& d, const Array& q) {
        forward_kinematics(md, d, vector_in(q, md.nq, "q"));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "body placements T_IB(q) into data");
  m.def(
      "frame_placement",
      [](const Model& md, Data& d, const Array& q, const std::string& frame) {
        forward_kinematics(md, d, vector_in(q, md.nq, "q"));
        const Transform T = frame_placement(md, d, md.frame_id(frame));
        return py::make_tuple(copy_out(Eigen::VectorXd(T.r)), copy_out(Eigen::MatrixXd(T.C)));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"),
      "(I_r_IF, C_IF) of a frame at q");
  m.def(
      "frame_jacobian",
      [](const Model& md, Data& d, const Array& q, const std::string& frame,
         const std::string& ref) {
        compute_joint_jacobians(md, d, vector_in(q, md.nq, "q"));
        Matrix6X J(6, md.nv);
        frame_jacobian(md, d, md.frame_id(frame), reference(ref), J);
        return copy_out(Eigen::MatrixXd(J));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"),
      py::arg("reference") = "world",
      "6×nv Jacobian [linear; angular] of a frame, v_F = J u, in rodyn's ReferenceFrame "
      "('world': world axes at the frame origin, 'body': the frame's axes)");
}

}  // namespace py_bind
}  // namespace rodyn
