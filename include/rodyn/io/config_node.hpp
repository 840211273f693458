#pragma once
/// A small read-only tree of scalars, sequences and maps (a scenario file's content) that
/// controller factories read their parameters from. Keeps yaml-cpp out of public headers.

#include <string>
#include <utility>
#include <vector>

#include "rodyn/math/types.hpp"

namespace rodyn {

/// A node of a scenario tree. Every node knows its path from the root ("controller.kp"),
/// the source file and line, so every error names the field:
///   "pendulum.yaml:12: controller.kp: expected 2 values (nv), got 3".
/// Accessors throw ParseError with that prefix.
class ConfigNode {
 public:
  enum class Kind { Null, Scalar, Sequence, Map };

  ConfigNode() = default;  ///< a Null node
  ConfigNode(Kind kind, std::string path, std::string source = {}, int line = -1);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_scalar() const { return kind_ == Kind::Scalar; }
  bool is_sequence() const { return kind_ == Kind::Sequence; }
  bool is_map() const { return kind_ == Kind::Map; }
  const std::string& path() const { return path_; }  ///< "controller.gains.kp", "" for the root
  const std::string& source() const { return source_; }
  int line() const { return line_; }  ///< 1-based line in the source, −1 when unknown
  /// "SOURCE:LINE: PATH" — the prefix of every error about this node.
  std::string where() const;
  /// Throws ParseError "where(): message".
  [[noreturn]] void fail(const std::string& message) const;

  // ---- maps ----------------------------------------------------------------------------------
  bool has(const std::string& key) const;  ///< a map with `key` (false for other kinds)
  /// The child `key`; @throws ParseError "PATH.key: missing (required)" when absent
  const ConfigNode& at(const std::string& key) const;
  /// A copy of the child `key`, or a Null node with path PATH.key when absent (optional fields).
  ConfigNode operator[](const std::string& key) const;
  std::vector<std::string> keys() const;  ///< in file order
  /// @throws ParseError naming the first key not in `allowed` (catches typos) and the allowed ones
  void check_keys(const std::vector<std::string>& allowed) const;

  // ---- sequences -----------------------------------------------------------------------------
  std::size_t size() const;  ///< elements of a sequence, entries of a map, 0 otherwise
  /// Element i of a sequence. @throws ParseError when not a sequence or out of range
  const ConfigNode& at(std::size_t i) const;

  // ---- scalars (@throws ParseError "PATH: expected a number, got 'x'") -----------------------
  const std::string& as_string() const;
  double as_double() const;  ///< finite numbers only ("inf"/".inf" accepted, NaN rejected)
  int as_int() const;
  bool as_bool() const;  ///< true/false/yes/no/on/off
  /// A sequence of numbers (or one number broadcast when `expected` ≥ 0). With expected ≥ 0
  /// the length must match: "PATH: expected 7 values (nv), got 6" (`what` names the size).
  Eigen::VectorXd as_vector(Eigen::Index expected = -1, const std::string& what = "") const;
  Vector3 as_vector3() const;

  double get(const std::string& key, double fallback) const;
  int get(const std::string& key, int fallback) const;
  bool get(const std::string& key, bool fallback) const;
  std::string get(const std::string& key, const std::string& fallback) const;
  std::string get(const std::string& key, const char* fallback) const;

  // ---- building (parsers) ------------------------------------------------------------------
  void set_scalar(std::string value) { value_ = std::move(value); }
  ConfigNode& add(const std::string& key, ConfigNode child);  ///< map entry
  ConfigNode& push_back(ConfigNode child);                    ///< sequence element

 private:
  Kind kind_ = Kind::Null;
  std::string path_, source_;
  int line_ = -1;
  std::string value_;
  std::vector<std::pair<std::string, ConfigNode>> map_;
  std::vector<ConfigNode> seq_;
};

/// Parses YAML text into a ConfigNode tree (yaml-cpp, private). `source` names the file in
/// errors. @throws ParseError "SOURCE:LINE: ..." for malformed YAML.
ConfigNode parse_yaml(const std::string& text, const std::string& source = "<string>");
/// Reads and parses a YAML file. @throws ParseError naming the file when it cannot be read.
ConfigNode load_yaml(const std::string& path);

}  // namespace rodyn
