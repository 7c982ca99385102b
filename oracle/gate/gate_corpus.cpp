#include "gate_corpus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/extreme_rays.hpp"

namespace celldda::gate {

const char* category_name(Category category) {
  switch (category) {
    case Category::uniform: return "uniform";
    case Category::half_integer: return "half-integer";
    case Category::integer: return "integer";
    case Category::near_boundary: return "near-boundary";
    case Category::lattice_direction: return "lattice-direction";
    case Category::huge_coordinate: return "huge-coordinate";
    case Category::tiny_direction: return "tiny-direction";
    case Category::long_ray: return "long";
    case Category::boundary_plane: return "boundary-plane";
    case Category::degenerate: return "degenerate";
    case Category::invalid: return "invalid";
    case Category::far_origin: return "far-origin";
    case Category::subnormal_direction: return "subnormal-direction";
    case Category::product_extremes: return "product-extremes";
    case Category::case_file: return "case-file";
  }
  return "unknown";
}

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): a full-period stream from any 64-bit state, so each
// ray's stream is seeded by hashing (seed, index) with no shared generator.
class Stream {
 public:
  Stream(std::uint64_t seed, std::uint64_t index) : state_(seed ^ (index * 0x9e3779b97f4a7c15u)) {
    next();
  }
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  int between(int low, int high) { return low + below(high - low + 1); }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }          // [0, 1)
  double uniform(double low, double high) { return low + (high - low) * unit(); }
  bool coin() { return (next() & 1) != 0; }
  double sign() { return coin() ? 1.0 : -1.0; }
  // A unit-ish random direction component (any sign, any mantissa).
  double component() { return uniform(-1, 1); }

 private:
  std::uint64_t state_;
};

// Category shares out of 1000, in enum order; long rays are few because they are costly.
constexpr int share[category_count] = {90, 90, 70, 100, 100, 90, 80, 20, 70, 60, 80, 60, 40, 50, 0};

Category pick_category(Stream& s) {
  int roll = s.below(1000);
  for (int c = 0; c < category_count; ++c) {
    if (roll < share[c]) return static_cast<Category>(c);
    roll -= share[c];
  }
  return Category::uniform;
}

double small_integer_direction(Stream& s) { return s.between(-4, 4); }

double nudged(Stream& s, double x) {
  for (int k = s.between(-4, 4); k != 0; k += k > 0 ? -1 : 1)
    x = std::nextafter(x, k > 0 ? INFINITY : -INFINITY);
  return x;
}

template <class T>
void copy_ray(const Ray<T>& ray, std::array<double, 8>& v) {
  for (int a = 0; a < 3; ++a) v[a] = ray.origin[a], v[3 + a] = ray.direction[a];
  v[6] = ray.t0, v[7] = ray.t1;
}

// A far-origin ray (testing::far_origin_ray) in the precision it is traced in: t0 from 2^50
// to 2^60 in double (2^20 to 2^30 in float), up to 3 ulps long, a few thousand cells at most.
template <class T>
void fill_far_origin(Stream& s, const double* d, std::array<double, 8>& v) {
  constexpr bool is_float = std::is_same_v<T, float>;
  std::array<double, 3> target{};
  std::array<T, 3> direction{};
  for (int a = 0; a < 3; ++a) target[a] = s.uniform(-64, 64), direction[a] = static_cast<T>(d[a]);
  const T t0 = static_cast<T>(std::ldexp(1 + s.unit(), is_float ? s.between(20, 30) : s.between(50, 60)));
  copy_ray(testing::far_origin_ray(direction, target, t0, s.between(0, 3)), v);
}

void fill(Stream& s, CorpusRay& r) {
  auto& v = r.values;
  double* o = &v[0];
  double* d = &v[3];
  double& t0 = v[6];
  double& t1 = v[7];
  for (int a = 0; a < 3; ++a) d[a] = s.coin() ? s.component() : small_integer_direction(s);
  t0 = s.coin() ? 0.0 : s.uniform(-4, 4);
  t1 = t0 + s.uniform(0, 24);
  switch (r.category) {
    case Category::uniform:
      for (int a = 0; a < 3; ++a) o[a] = s.uniform(-100, 100), d[a] = s.component();
      break;
    case Category::half_integer:
      for (int a = 0; a < 3; ++a) o[a] = s.between(-64, 64) * 0.5;
      t0 = s.between(-8, 8) * 0.25, t1 = t0 + s.between(0, 64) * 0.25;
      break;
    case Category::integer:
      for (int a = 0; a < 3; ++a) o[a] = s.between(-64, 64);
      t0 = s.between(-8, 8) * 0.5, t1 = t0 + s.between(0, 48) * 0.5;
      break;
    case Category::near_boundary:
      for (int a = 0; a < 3; ++a) o[a] = nudged(s, s.between(-64, 64) * 0.5);
      t0 = s.coin() ? 0.0 : nudged(s, 0.0);
      t1 = t0 + s.between(0, 32) * 0.5;
      break;
    case Category::lattice_direction: {
      bool moving = false;
      for (int a = 0; a < 3; ++a) {
        o[a] = s.between(-64, 64) * 0.25;
        d[a] = small_integer_direction(s) * std::ldexp(1.0, s.between(-2, 1));
        moving = moving || d[a] != 0;
      }
      if (!moving) d[s.below(3)] = s.sign();
      t0 = s.between(-16, 16) * 0.125, t1 = t0 + s.between(0, 128) * 0.125;
      break;
    }
    case Category::huge_coordinate:
      for (int a = 0; a < 3; ++a) {
        const double magnitude = std::ldexp(1.0, s.between(20, 29)) * (1 + s.unit());
        o[a] = s.sign() * (s.coin() ? std::floor(magnitude) + 0.5 * s.below(2) : magnitude);
      }
      t1 = t0 + s.uniform(0, 40);
      break;
    case Category::tiny_direction: {
      // Every component tiny, so that a range scaled to cross a few cells stays in int32;
      // or one tiny component beside ordinary ones over an ordinary range.
      const bool float_ray = r.precision == text::Precision::float32;
      const int lowest = float_ray ? -149 : -1074;
      for (int a = 0; a < 3; ++a) o[a] = s.between(-32, 32) * 0.5 + (s.coin() ? s.unit() : 0);
      if (s.coin()) {
        const int e = s.between(float_ray ? -120 : -1000, -8);
        for (int a = 0; a < 3; ++a) d[a] = s.below(4) == 0 ? 0.0 : s.component() * std::ldexp(1.0, e);
        d[s.below(3)] = s.sign() * std::ldexp(1.0, e);
        t0 = 0, t1 = std::ldexp(s.uniform(0, 16), -e);
      } else {
        d[s.below(3)] = s.sign() * std::ldexp(1.0, s.between(lowest, -60));
      }
      break;
    }
    case Category::long_ray: {
      for (int a = 0; a < 3; ++a) o[a] = s.uniform(-8, 8), d[a] = s.component();
      const double length = s.below(20) == 0 ? 40000 : s.uniform(500, 6000);
      t0 = 0, t1 = length;
      break;
    }
    case Category::boundary_plane:
      for (int a = 0; a < 3; ++a) o[a] = s.uniform(-20, 20);
      for (int planes = s.between(1, 2); planes > 0; --planes) {
        const int a = s.below(3);
        o[a] = s.between(-40, 40) * 0.5;
        d[a] = s.coin() ? 0.0 : -0.0;
      }
      if (d[0] == 0 && d[1] == 0 && d[2] == 0) d[s.below(3)] = s.sign();
      break;
    case Category::degenerate:
      for (int a = 0; a < 3; ++a) {
        o[a] = s.coin() ? s.between(-16, 16) * 0.5 : s.uniform(-16, 16);
        if (s.below(4) == 0) d[a] = -0.0;
      }
      if (d[0] == 0 && d[1] == 0 && d[2] == 0) d[s.below(3)] = 1;
      if (s.coin()) o[s.below(3)] = -0.0;
      t1 = t0 = s.coin() ? s.between(-8, 8) * 0.25 : s.uniform(-8, 8);
      break;
    case Category::far_origin:
      if (d[0] == 0 && d[1] == 0 && d[2] == 0) d[s.below(3)] = s.sign();
      if (r.precision == text::Precision::float32)
        fill_far_origin<float>(s, d, v);
      else
        fill_far_origin<double>(s, d, v);
      break;
    case Category::subnormal_direction: {
      // Components up to 2^digits times the smallest subnormal and t up to the largest
      // value: t d is a few cells, and quotients lie beyond the corrected rounding's range.
      const bool float_ray = r.precision == text::Precision::float32;
      const int lowest = float_ray ? -149 : -1074;
      const double digits = float_ray ? 0x1p23 : 0x1p52;
      const double largest = float_ray ? std::numeric_limits<float>::max() : std::numeric_limits<double>::max();
      for (int a = 0; a < 3; ++a) {
        o[a] = s.coin() ? nudged(s, s.between(-16, 16) * 0.5) : s.uniform(-16, 16);
        d[a] = s.below(4) == 0 ? 0.0 : s.sign() * std::ldexp(std::floor(s.unit() * digits) + 1, lowest);
      }
      d[s.below(3)] = s.sign() * std::ldexp(std::floor((1 + s.unit()) * digits / 2), lowest);
      t1 = largest * (0.5 + 0.5 * s.unit());
      t0 = s.coin() ? 0.0 : t1 * s.unit();
      break;
    }
    case Category::product_extremes: {
      r.precision = text::Precision::float64;  // float products never leave the range
      const auto range = static_cast<testing::ProductRange>(s.below(3));
      const std::uint64_t e = (std::uint64_t{1} << 52) + 1 + 2 * (s.next() >> 15);  // odd, < 2^54 / 3
      copy_ray(testing::near_tie_ray(range, e, s.coin(), s.coin(), s.between(-16, 16), s.between(-16, 16) * 0.5), v);
      const int rotation = s.below(3);
      std::rotate(&v[0], &v[rotation], &v[3]);
      std::rotate(&v[3], &v[3 + rotation], &v[6]);
      break;
    }
    case Category::case_file: break;  // never drawn: case files supply their own rays
    case Category::invalid: {
      for (int a = 0; a < 3; ++a) o[a] = s.uniform(-8, 8);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const double inf = std::numeric_limits<double>::infinity();
      switch (s.below(5)) {
        case 0: v[s.below(8)] = s.coin() ? nan : s.sign() * inf; break;
        case 1: d[0] = s.coin() ? 0.0 : -0.0, d[1] = -0.0, d[2] = 0.0; break;
        case 2: std::swap(t0, t1), t0 += 1; break;
        case 3: o[s.below(3)] = s.sign() * std::ldexp(1.0, s.between(31, 40)); break;
        default: d[0] = 1, t1 = std::ldexp(1.0, s.between(31, 60)); break;
      }
      break;
    }
  }
}

}  // namespace

CorpusRay corpus_ray(std::uint64_t seed, std::uint64_t index) {
  Stream s(seed, index);
  CorpusRay r;
  r.category = pick_category(s);
  r.precision = s.coin() ? text::Precision::float32 : text::Precision::float64;
  r.grid.convention = s.coin() ? Convention::cell : Convention::node;
  static constexpr unsigned levels[4] = {0, 0, 3, 7};
  r.grid.level = levels[s.below(4)];
  fill(s, r);
  if (r.precision == text::Precision::float32)
    for (double& x : r.values) x = static_cast<double>(static_cast<float>(x));
  return r;
}

}  // namespace celldda::gate
