// Python values <-> YAML, so Scenario.from_dict / to_dict and Scenario.set speak the YAML's keys
// and go through the one scenario loader (its validation and messages).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>

#include "core/error.h"
#include "python/bindings/bindings.h"

namespace swarmform::python {

namespace {

// A double as YAML reads it back to the same value.
std::string number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

// Deeper than the YAML parser reads back (and a dict that holds itself never ends).
constexpr int kMaxDepth = 100;

void emit(YAML::Emitter& out, const py::handle& v, const std::string& what, int depth) {
  if (depth > kMaxDepth)
    throw core::InputError(what, 0, "the value nests deeper than " + std::to_string(kMaxDepth) +
                                        " levels (or holds itself)",
                           "plain values, lists and dicts nested at most " + std::to_string(kMaxDepth) + " deep");
  if (v.is_none()) {
    out << YAML::Null;
  } else if (py::isinstance<py::bool_>(v)) {
    out << (v.cast<bool>() ? "true" : "false");
  } else if (py::isinstance<py::int_>(v)) {
    out << py::str(v).cast<std::string>();
  } else if (py::isinstance<py::float_>(v)) {
    out << number(v.cast<double>());
  } else if (py::isinstance<py::str>(v)) {
    out << YAML::DoubleQuoted << v.cast<std::string>();
  } else if (py::isinstance<py::dict>(v)) {
    out << YAML::BeginMap;
    for (const auto& [k, val] : v.cast<py::dict>()) {
      out << YAML::Key << py::str(k).cast<std::string>() << YAML::Value;
      emit(out, val, what, depth + 1);
    }
    out << YAML::EndMap;
  } else if (py::hasattr(v, "tolist")) {  // NumPy arrays and scalars
    emit(out, v.attr("tolist")(), what, depth + 1);
  } else if (py::isinstance<py::sequence>(v)) {
    out << YAML::BeginSeq;
    for (const auto& item : v.cast<py::sequence>()) emit(out, item, what, depth + 1);
    out << YAML::EndSeq;
  } else if (py::hasattr(v, "__float__")) {
    out << number(py::reinterpret_borrow<py::object>(v).attr("__float__")().cast<double>());
  } else {
    throw py::type_error("swarmform: cannot write a " + py::str(py::type::of(v).attr("__name__")).cast<std::string>() +
                         " into a scenario (expected None, bool, int, float, str, list or dict)");
  }
}

py::object scalar(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return py::str(s);  // quoted: always text
  static const std::regex integer(R"([-+]?[0-9]+)");
  static const std::regex real(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return py::none();
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  if (std::regex_match(s, integer)) return py::int_(py::str(s));
  if (std::regex_match(s, real)) return py::float_(std::stod(s));
  if (s == ".inf" || s == "+.inf" || s == ".Inf") return py::float_(INFINITY);
  if (s == "-.inf" || s == "-.Inf") return py::float_(-INFINITY);
  if (s == ".nan" || s == ".NaN") return py::float_(NAN);
  return py::str(s);
}

py::object convert(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : n) d[py::str(kv.first.Scalar())] = convert(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& item : n) l.append(convert(item));
      return l;
    }
    case YAML::NodeType::Scalar:
      return scalar(n);
    default:
      return py::none();
  }
}

}  // namespace

std::string toYaml(const py::handle& value, bool flow, const std::string& what) {
  YAML::Emitter out;
  if (flow) out << YAML::Flow;
  emit(out, value, what, 0);
  return out.c_str();
}

py::object fromYaml(const std::string& text) { return convert(YAML::Load(text)); }

}  // namespace swarmform::python
