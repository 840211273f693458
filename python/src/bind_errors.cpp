// rodyn's typed errors as Python exception classes that keep the message:
//   rodyn.Error (RuntimeError) > ParseError, ModelError, SizeError, DomainError
//   (> SingularInertiaError, SingularContactError), NameError, StateError, InternalError
#include "common.hpp"

namespace rodyn {
namespace py_bind {

void bind_errors(py::module_& m) {
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<ParseError> parse(m, "ParseError", error.ptr());
  static py::exception<ModelError> model(m, "ModelError", error.ptr());
  static py::exception<SizeError> size(m, "SizeError", error.ptr());
  static py::exception<DomainError> domain(m, "DomainError", error.ptr());
  static py::exception<SingularInertiaError> inertia(m, "SingularInertiaError", domain.ptr());
  static py::exception<SingularContactError> contact(m, "SingularContactError", domain.ptr());
  static py::exception<NameError> name(m, "NameError", error.ptr());
  static py::exception<StateError> state(m, "StateError", error.ptr());
  static py::exception<InternalError> internal(m, "InternalError", error.ptr());
  // most derived first
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SingularInertiaError& e) {
      inertia(e.what());
    } catch (const SingularContactError& e) {
      contact(e.what());
    } catch (const ParseError& e) {
      parse(e.what());
    } catch (const ModelError& e) {
      model(e.what());
    } catch (const SizeError& e) {
      size(e.what());
    } catch (const DomainError& e) {
      domain(e.what());
    } catch (const NameError& e) {
      name(e.what());
    } catch (const StateError& e) {
      state(e.what());
    } catch (const InternalError& e) {
      internal(e.what());
    } catch (const Error& e) {
      error(e.what());
    }
  });
}

}  // namespace py_bind
}  // namespace rodyn
