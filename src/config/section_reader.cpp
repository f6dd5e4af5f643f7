#include "config/section_reader.hpp"

#include <fmt/format.h>

#include "tiltsim/core/unreachable.hpp"

namespace tiltsim::config {
namespace {

bool inside_lower(const Bounds& b, double x) {
  switch (b.lower) {
    case BoundKind::kNone:
      return true;
    case BoundKind::kInclusive:
      return x >= b.min;
    case BoundKind::kExclusive:
      return x > b.min;
  }
  unreachable();
}

bool inside_upper(const Bounds& b, double x) {
  switch (b.upper) {
    case BoundKind::kNone:
      return true;
    case BoundKind::kInclusive:
      return x <= b.max;
    case BoundKind::kExclusive:
      return x < b.max;
  }
  unreachable();
}

// "(0, 180]" for two bounds.
std::string interval_text(const Bounds& b) {
  return fmt::format("{}{}, {}{}", b.lower == BoundKind::kInclusive ? "[" : "(", b.min, b.max,
                     b.upper == BoundKind::kInclusive ? "]" : ")");
}

// "> 0", ">= 1", "< 5" for one bound.
std::string one_bound_text(const Bounds& b) {
  if (b.lower != BoundKind::kNone) {
    return fmt::format("{} {}", b.lower == BoundKind::kInclusive ? ">=" : ">", b.min);
  }
  return fmt::format("{} {}", b.upper == BoundKind::kInclusive ? "<=" : "<", b.max);
}

bool both(const Bounds& b) { return b.lower != BoundKind::kNone && b.upper != BoundKind::kNone; }

template <int N>
Eigen::Matrix<double, N, 1> read_vector(const YamlValue& v, const KeySpec& spec) {
  if (spec.length != N) throw std::logic_error(fmt::format("{} is not {} numbers", spec.key, N));
  Eigen::Matrix<double, N, 1> x;
  if constexpr (N == 3) {
    x = v.as_vector3();
  } else {
    x = v.as_vector4();
  }
  for (int i = 0; i < N; ++i) {
    const std::string problem = bounds_problem(spec.bounds, x[i], fmt::format("{}", x[i]));
    if (!problem.empty()) v.fail(fmt::format("element {} {}", i, problem));
  }
  return x;
}

}  // namespace

std::string bounds_problem(const Bounds& b, double x, std::string_view x_text) {
  if (inside_lower(b, x) && inside_upper(b, x)) return {};
  if (both(b)) {
    return fmt::format("must lie in {}{} (got {}){}", interval_text(b), b.said_unit, x_text,
                       b.note);
  }
  return fmt::format("must be {}{} (got {}){}", one_bound_text(b), b.said_unit, x_text, b.note);
}

double read_number(const YamlValue& v, const KeySpec& spec) {
  const double x = v.as_double();
  const std::string problem = bounds_problem(spec.bounds, x, fmt::format("{}", x));
  if (!problem.empty()) v.fail(problem);
  return x;
}

long read_whole_number(const YamlValue& v, const KeySpec& spec) {
  const long x = v.as_long();
  const std::string problem =
      bounds_problem(spec.bounds, static_cast<double>(x), fmt::format("{}", x));
  if (!problem.empty()) v.fail(problem);
  return x;
}

Eigen::Vector3d read_vector3(const YamlValue& v, const KeySpec& spec) {
  return read_vector<3>(v, spec);
}

RotorVector read_vector4(const YamlValue& v, const KeySpec& spec) {
  return read_vector<4>(v, spec);
}

Interval read_interval(const YamlValue& v, const KeySpec& spec) {
  if (!v.node.IsSequence()) v.fail("expected [min, max], a sequence of two numbers");
  if (v.node.size() != 2)
    v.fail(fmt::format("expected [min, max], two numbers, got {}", v.node.size()));
  const std::vector<YamlValue> items = v.as_sequence();
  const Interval r{items[0].as_double(), items[1].as_double()};
  if (!(r.min < r.max)) v.fail(fmt::format("min must be < max (got [{}, {}])", r.min, r.max));
  const Bounds& b = spec.bounds;
  if (both(b)) {
    if (!(inside_lower(b, r.min) && inside_upper(b, r.max))) {
      v.fail(fmt::format("must lie in {}{} (got [{}, {}])", interval_text(b), b.said_unit, r.min,
                         r.max));
    }
  } else if (b.lower != BoundKind::kNone) {
    if (!inside_lower(b, r.min))
      v.fail(fmt::format("min must be {}{} (got {})", one_bound_text(b), b.said_unit, r.min));
  } else if (b.upper != BoundKind::kNone) {
    if (!inside_upper(b, r.max))
      v.fail(fmt::format("max must be {}{} (got {})", one_bound_text(b), b.said_unit, r.max));
  }
  return r;
}

std::string read_name(const YamlValue& v, const KeySpec& spec) {
  const std::string name = v.as_string();
  std::string list;
  for (const std::string_view n : spec.names) {
    if (n == name) return name;
    list += (list.empty() ? "" : ", ") + std::string(n);
  }
  v.fail(fmt::format("unknown {} '{}' (expected: {})", spec.name_noun, name, list));
}

SectionReader::SectionReader(YamlValue map, const Section& section)
    : section_(section), map_(std::move(map)) {}

const KeySpec& SectionReader::spec(std::string_view key) const {
  const KeySpec* spec = find_key(section_, key);
  if (spec == nullptr) {
    throw std::logic_error(fmt::format("'{}' is not a key of {}", key, section_.title));
  }
  return *spec;
}

const KeySpec& SectionReader::checked(std::string_view key, ValueKind kind) const {
  const KeySpec& s = spec(key);
  if (s.kind != kind) {
    throw std::logic_error(fmt::format("{}.{} read as another kind", section_.title, key));
  }
  return s;
}

bool SectionReader::has(std::string_view key) const { return map_.has(std::string(spec(key).key)); }

YamlValue SectionReader::take(std::string_view key) {
  const std::string name(spec(key).key);
  return spec(key).required ? map_.required(name) : map_.optional(name);
}

double SectionReader::number(std::string_view key) {
  return read_number(take(key), checked(key, ValueKind::kNumber));
}

long SectionReader::whole_number(std::string_view key) {
  return read_whole_number(take(key), checked(key, ValueKind::kWholeNumber));
}

bool SectionReader::boolean(std::string_view key) {
  checked(key, ValueKind::kBoolean);
  return take(key).as_bool();
}

Eigen::Vector3d SectionReader::vector3(std::string_view key) {
  return read_vector3(take(key), checked(key, ValueKind::kVector));
}

RotorVector SectionReader::vector4(std::string_view key) {
  return read_vector4(take(key), checked(key, ValueKind::kVector));
}

Interval SectionReader::interval(std::string_view key) {
  return read_interval(take(key), checked(key, ValueKind::kInterval));
}

std::vector<YamlValue> SectionReader::maps(std::string_view key) {
  checked(key, ValueKind::kMapList);
  return take(key).as_sequence();
}

}  // namespace tiltsim::config
