#include "rodyn/io/config_node.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "rodyn/core/error.hpp"

namespace rodyn {

namespace {

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const char* kind_name(ConfigNode::Kind k) {
  switch (k) {
    case ConfigNode::Kind::Null: return "nothing";
    case ConfigNode::Kind::Scalar: return "a scalar";
    case ConfigNode::Kind::Sequence: return "a list";
    case ConfigNode::Kind::Map: return "a map";
  }
  return "?";
}

}  // namespace

ConfigNode::ConfigNode(Kind kind, std::string path, std::string source, int line)
    : kind_(kind), path_(std::move(path)), source_(std::move(source)), line_(line) {}

std::string ConfigNode::where() const {
  std::string s = source_.empty() ? "<scenario>" : source_;
  if (line_ > 0) s += ":" + std::to_string(line_);
  s += ": ";
  s += path_.empty() ? "(root)" : path_;
  return s;
}

void ConfigNode::fail(const std::string& message) const {
  throw ParseError(where() + ": " + message);
}

bool ConfigNode::has(const std::string& key) const {
  if (kind_ != Kind::Map) return false;
  for (const auto& kv : map_)
    if (kv.first == key) return true;
  return false;
}

const ConfigNode& ConfigNode::at(const std::string& key) const {
  if (kind_ == Kind::Map)
    for (const auto& kv : map_)
      if (kv.first == key) return kv.second;
  if (kind_ != Kind::Map && kind_ != Kind::Null)
    fail("expected a map with '" + key + "', got " + kind_name(kind_));
  throw ParseError(where() + ": '" + child_path(path_, key) + "' is missing (required)");
}

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (kind_ == Kind::Map)
    for (const auto& kv : map_)
      if (kv.first == key) return kv.second;
  if (kind_ != Kind::Map && kind_ != Kind::Null)
    fail("expected a map, got " + std::string(kind_name(kind_)));
  return ConfigNode(Kind::Null, child_path(path_, key), source_, line_);
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> k;
  for (const auto& kv : map_) k.push_back(kv.first);
  return k;
}

void ConfigNode::check_keys(const std::vector<std::string>& allowed) const {
  if (kind_ == Kind::Null) return;
  if (kind_ != Kind::Map) fail("expected a map, got " + std::string(kind_name(kind_)));
  for (const auto& kv : map_) {
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || a == kv.first;
    if (!ok) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      kv.second.fail("unknown field '" + kv.first + "' (known: " + list + ")");
    }
  }
}

std::size_t ConfigNode::size() const {
  if (kind_ == Kind::Sequence) return seq_.size();
  if (kind_ == Kind::Map) return map_.size();
  return 0;
}

const ConfigNode& ConfigNode::at(std::size_t i) const {
  if (kind_ != Kind::Sequence) fail("expected a list, got " + std::string(kind_name(kind_)));
  if (i >= seq_.size())
    fail("index " + std::to_string(i) + " out of range (" + std::to_string(seq_.size()) +
         " elements)");
  return seq_[i];
}

const std::string& ConfigNode::as_string() const {
  if (kind_ != Kind::Scalar) fail("expected a value, got " + std::string(kind_name(kind_)));
  return value_;
}

double ConfigNode::as_double() const {
  const std::string& s = as_string();
  if (s == "inf" || s == ".inf" || s == "+inf" || s == ".Inf") return INFINITY;
  if (s == "-inf" || s == "-.inf" || s == "-.Inf") return -INFINITY;
  std::size_t pos = 0;
  double x = 0.0;
  try {
    x = std::stod(s, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos == 0 || pos != s.size() || std::isnan(x)) fail("expected a number, got '" + s + "'");
  return x;
}

int ConfigNode::as_int() const {
  const double x = as_double();
  if (x != std::floor(x) || std::abs(x) > 2e9) fail("expected an integer, got '" + value_ + "'");
  return static_cast<int>(x);
}

bool ConfigNode::as_bool() const {
  const std::string& s = as_string();
  if (s == "true" || s == "yes" || s == "on" || s == "True" || s == "1") return true;
  if (s == "false" || s == "no" || s == "off" || s == "False" || s == "0") return false;
  fail("expected true or false, got '" + s + "'");
}

Eigen::VectorXd ConfigNode::as_vector(Eigen::Index expected, const std::string& what) const {
  if (kind_ == Kind::Scalar && expected >= 0)
    return Eigen::VectorXd::Constant(expected, as_double());
  if (kind_ != Kind::Sequence)
    fail("expected a list of numbers, got " + std::string(kind_name(kind_)));
  if (expected >= 0 && static_cast<Eigen::Index>(seq_.size()) != expected)
    fail("expected " + std::to_string(expected) + " values" +
         (what.empty() ? "" : " (" + what + ")") + ", got " + std::to_string(seq_.size()));
  Eigen::VectorXd x(static_cast<Eigen::Index>(seq_.size()));
  for (std::size_t i = 0; i < seq_.size(); ++i)
    x[static_cast<Eigen::Index>(i)] = seq_[i].as_double();
  return x;
}

Vector3 ConfigNode::as_vector3() const { return as_vector(3, "x, y, z"); }

double ConfigNode::get(const std::string& key, double fallback) const {
  const ConfigNode n = (*this)[key];
  return n.is_null() ? fallback : n.as_double();
}
int ConfigNode::get(const std::string& key, int fallback) const {
  const ConfigNode n = (*this)[key];
  return n.is_null() ? fallback : n.as_int();
}
bool ConfigNode::get(const std::string& key, bool fallback) const {
  const ConfigNode n = (*this)[key];
  return n.is_null() ? fallback : n.as_bool();
}
std::string ConfigNode::get(const std::string& key, const std::string& fallback) const {
  const ConfigNode n = (*this)[key];
  return n.is_null() ? fallback : n.as_string();
}
std::string ConfigNode::get(const std::string& key, const char* fallback) const {
  return get(key, std::string(fallback));
}

ConfigNode& ConfigNode::add(const std::string& key, ConfigNode child) {
  kind_ = Kind::Map;
  map_.emplace_back(key, std::move(child));
  return map_.back().second;
}

ConfigNode& ConfigNode::push_back(ConfigNode child) {
  kind_ = Kind::Sequence;
  seq_.push_back(std::move(child));
  return seq_.back();
}

namespace {

ConfigNode convert(const YAML::Node& y, const std::string& path, const std::string& source) {
  const int line = y.Mark().line >= 0 ? y.Mark().line + 1 : -1;
  switch (y.Type()) {
    case YAML::NodeType::Scalar: {
      ConfigNode n(ConfigNode::Kind::Scalar, path, source, line);
      n.set_scalar(y.Scalar());
      return n;
    }
    case YAML::NodeType::Sequence: {
      ConfigNode n(ConfigNode::Kind::Sequence, path, source, line);
      std::size_t i = 0;
      for (const YAML::Node& e : y)
        n.push_back(convert(e, path + "[" + std::to_string(i++) + "]", source));
      return n;
    }
    case YAML::NodeType::Map: {
      ConfigNode n(ConfigNode::Kind::Map, path, source, line);
      for (const auto& kv : y) {
        const std::string key = kv.first.as<std::string>();
        if (n.has(key))
          throw ParseError(source + ":" + std::to_string(kv.first.Mark().line + 1) +
                           ": duplicate key '" + child_path(path, key) + "'");
        n.add(key, convert(kv.second, child_path(path, key), source));
      }
      return n;
    }
    default: return ConfigNode(ConfigNode::Kind::Null, path, source, line);
  }
}

}  // namespace

ConfigNode parse_yaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  return convert(root, "", source);
}

ConfigNode load_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path + ": cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_yaml(ss.str(), path);
}

}  // namespace rodyn
