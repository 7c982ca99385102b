#include "shrink.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace celldda::gate {

template <class T>
FailureShape shape_of(const std::vector<Entry<T>>& candidate, const RoundedAnswer<T>& oracle,
                      const Comparison& comparison) {
  using Kind = FailureShape::Kind;
  FailureShape shape;
  if (comparison.fault != Fault::none) {
    shape.kind = Kind::fault;
    shape.fault = comparison.fault;
    return shape;
  }
  if (comparison.rejection_differs) {
    shape.kind = Kind::rejection;
    return shape;
  }
  const std::size_t i = comparison.first_difference;
  const bool has_candidate = i < candidate.size(), has_oracle = i < oracle.entries.size();
  if (!has_candidate && !has_oracle) shape.kind = Kind::truncation;
  else if (!has_candidate) shape.kind = Kind::candidate_shorter;
  else if (!has_oracle) shape.kind = Kind::candidate_longer;
  else if (candidate[i].ijk != oracle.entries[i].ijk) shape.kind = Kind::cell;
  else if (candidate[i].t_enter != oracle.entries[i].t_enter) shape.kind = Kind::t_enter;
  else shape.kind = Kind::t_exit;
  return shape;
}

std::string describe(const FailureShape& shape) {
  using Kind = FailureShape::Kind;
  switch (shape.kind) {
    case Kind::fault:
      return shape.fault == Fault::unparsable ? "answer unparsable"
             : shape.fault == Fault::missing  ? "no answer"
                                              : "differs (not shrunk)";
    case Kind::rejection: return "rejection differs";
    case Kind::cell: return "first differing entry has another cell";
    case Kind::t_enter: return "first differing entry has another t_enter";
    case Kind::t_exit: return "first differing entry has another t_exit";
    case Kind::candidate_shorter: return "candidate's list ends early";
    case Kind::candidate_longer: return "candidate's list goes on";
    case Kind::truncation: return "cut at the cap differently";
  }
  return "unknown";
}

namespace {

// `x` kept to its `bits` leading significant bits (rounded to nearest).
double with_bits(double x, int bits) {
  if (x == 0 || !std::isfinite(x)) return x;
  int exponent = 0;
  const double mantissa = std::frexp(x, &exponent);  // [0.5, 1)
  return std::ldexp(std::nearbyint(std::ldexp(mantissa, bits)), exponent - bits);
}

int significant_bits(double x) {
  for (int bits = 1; bits < 64; ++bits)
    if (with_bits(x, bits) == x) return bits;
  return 64;
}

using Values = std::array<double, 8>;

// One round's candidates of one kind of simplification.
std::vector<Values> moves(const Values& ray, int kind) {
  std::vector<Values> out;
  const auto with = [&](int index, double value) {
    if (!(value == ray[index]) || std::signbit(value) != std::signbit(ray[index])) {
      Values next = ray;
      next[index] = value;
      out.push_back(next);
    }
  };
  const double t0 = ray[6], t1 = ray[7];
  switch (kind) {
    case 0:  // a shorter range: either half
      if (t1 > t0 && std::isfinite(t1 - t0)) {
        const double middle = t0 + (t1 - t0) / 2;
        with(7, middle);
        with(6, middle);
      }
      break;
    case 1:  // components to 0
      for (int i = 0; i < 8; ++i)
        if (ray[i] != 0) with(i, 0.0);
      break;
    case 2:  // simple fractions, same sign, not larger
      for (int i = 0; i < 8; ++i)
        for (double v : {1.0, 0.5, 0.25, 0.75, 2.0, 1.5})
          if (std::isfinite(ray[i]) && v < std::fabs(ray[i])) with(i, std::copysign(v, ray[i]));
      break;
    case 3:  // fewer significant bits
      for (int i = 0; i < 8; ++i) {
        const int bits = significant_bits(ray[i]);
        for (int b : {1, 2, 4, 8, 12, 16, 20, 24, 32, 40, 48})
          if (b < bits) with(i, with_bits(ray[i], b));
      }
      break;
    default:  // smaller magnitudes: halved, or the integer part dropped
      for (int i = 0; i < 8; ++i) {
        if (!std::isfinite(ray[i]) || ray[i] == 0) continue;
        with(i, ray[i] / 2);
        with(i, ray[i] - std::trunc(ray[i]));
      }
      break;
  }
  return out;
}

constexpr int move_kinds = 5;

}  // namespace

Values shrink_ray(const Values& ray, bool is_float, const FailureShape& shape, const EvaluateBatch& evaluate,
                  std::size_t max_evaluations) {
  Values current = ray;
  std::size_t evaluations = 0;
  for (int kind = 0; kind < move_kinds && evaluations < max_evaluations;) {
    std::vector<Values> tried = moves(current, kind);
    if (is_float)  // a float ray stays a float ray
      for (Values& values : tried)
        for (double& v : values) v = static_cast<double>(static_cast<float>(v));
    if (tried.size() > max_evaluations - evaluations) tried.resize(max_evaluations - evaluations);
    evaluations += tried.size();
    const std::vector<std::optional<FailureShape>> shapes = tried.empty() ? decltype(shapes){} : evaluate(tried);
    std::size_t taken = tried.size();
    for (std::size_t i = 0; i < tried.size(); ++i)
      if (shapes[i] && *shapes[i] == shape && tried[i] != current) {
        taken = i;
        break;
      }
    if (taken == tried.size()) {
      ++kind;
      continue;
    }
    current = tried[taken];
    kind = 0;
  }
  return current;
}

std::string shortest_decimal(double value, bool is_float) {
  char text[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    const double back = is_float ? static_cast<double>(std::strtof(text, nullptr)) : std::strtod(text, nullptr);
    if (back == value || (std::isnan(back) && std::isnan(value))) break;
  }
  return text;
}

template FailureShape shape_of<float>(const std::vector<Entry<float>>&, const RoundedAnswer<float>&, const Comparison&);
template FailureShape shape_of<double>(const std::vector<Entry<double>>&, const RoundedAnswer<double>&,
                                       const Comparison&);

}  // namespace celldda::gate
