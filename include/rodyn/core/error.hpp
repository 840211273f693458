#pragma once
/// Typed errors raised by every public entry point (DESIGN.md "Bad input").
/// Each message names the argument, file or element at fault and the reason.

#include <stdexcept>
#include <string>
#include <utility>

namespace rodyn {

/// Base class of every error rodyn throws.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Malformed input file (URDF, JSON, scenario): names the file, element and, when known, the line.
class ParseError : public Error {
 public:
  using Error::Error;
};

/// A model that parses but is not physical or not a tree (negative mass, cyclic tree, ...).
class ModelError : public Error {
 public:
  using Error::Error;
};

/// An argument of the wrong length: "q: expected 7, got 6".
class SizeError : public Error {
 public:
  using Error::Error;
};

/// A value outside its domain: non-finite numbers, a quaternion far from unit norm, a
/// parametrization evaluated at its singularity.
class DomainError : public Error {
 public:
  using Error::Error;
};

/// An articulated-body pivot D_i = S_iᵀ IA_i S_i + a_i that is not positive: M(q) is singular
/// or indefinite (a massless chain, a negative principal moment) and forward dynamics has no
/// answer. Raised by aba, compute_minverse and the simulators built on them; `joint()` names
/// the joint whose pivot failed.
class SingularInertiaError : public DomainError {
 public:
  SingularInertiaError(const std::string& what, std::string joint)
      : DomainError(what), joint_(std::move(joint)) {}
  const std::string& joint() const { return joint_; }

 private:
  std::string joint_;
};

/// A contact operator J_c M⁻¹ J_cᵀ (Delassus matrix) that cannot be inverted: the contacts
/// are redundant (more independent rows asked than the robot can hold, e.g. two 6-D soles on
/// one body) or degenerate. Raised by the rigid-contact dynamics when no proximal
/// regularisation is asked for.
class SingularContactError : public DomainError {
 public:
  using DomainError::DomainError;
};

/// Lookup of an unknown joint, body or frame name; lists the closest names.
class NameError : public Error {
 public:
  using Error::Error;
};

/// An algorithm called on a Data whose earlier stage was not computed.
class StateError : public Error {
 public:
  using Error::Error;
};

/// A broken internal invariant (a bug in rodyn, never the user's input).
class InternalError : public Error {
 public:
  using Error::Error;
};

}  // namespace rodyn
