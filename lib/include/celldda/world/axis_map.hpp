// World space for axis-aligned linear maps (contract section 10): per axis, the index-space
// coordinate u maps to the world coordinate x = translation + scale * u, exactly, in real
// arithmetic. OpenVDB's ScaleMap, ScaleTranslateMap, UniformScaleMap, UniformScaleTranslateMap
// and TranslationMap are such maps, and so is a NanoVDB map whose matrix is diagonal.
//
// The validated range is what the exact world traversal stands on: with |scale| in
// [2^-400, 2^400] and |translation| <= 2^400, scale * m for any index boundary m (0 or a
// multiple of 1/2 with 1/2 <= |m| < 2^63) is exactly a two_product pair (its rounded magnitude
// lies in [2^-401, 2^463], inside product_is_exact's [2^-969, 2^1023]), and translation +
// scale * m minus a finite origin does not overflow (it rounds to at most the largest double).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace celldda::world {

/// Why a map cannot be used for exact world-space traversal. `none` means it can.
enum class MapError : std::uint8_t {
  none,
  non_finite,            ///< a scale or translation component is NaN or infinite
  zero_scale,            ///< a scale component is zero: the map is singular
  scale_out_of_range,    ///< a |scale| component outside [2^-400, 2^400]
  translation_out_of_range,  ///< a |translation| component above 2^400
  not_axis_aligned,      ///< an affine map with rotation or shear: transform the ray instead
  not_linear,            ///< a non-linear map (OpenVDB's frustum): no exact world traversal
};

/// A reason in words, for messages.
constexpr const char* describe(MapError error) {
  switch (error) {
    case MapError::none: return "none";
    case MapError::non_finite: return "non-finite scale or translation";
    case MapError::zero_scale: return "zero scale";
    case MapError::scale_out_of_range: return "scale outside [2^-400, 2^400]";
    case MapError::translation_out_of_range: return "translation above 2^400";
    case MapError::not_axis_aligned: return "map is not axis-aligned (rotation or shear)";
    case MapError::not_linear: return "map is not linear (frustum)";
  }
  return "unknown";
}

/// A validated axis-aligned linear map: world x_a = translation[a] + scale[a] * u_a, where u is
/// the index-space coordinate (voxel i spans u in [i - h, i + 1 - h)). A negative scale
/// mirrors its axis. The default is the identity (index space itself).
class AxisMap {
 public:
  AxisMap() = default;

  /// Checks the components (every scale first, then every translation) and, when they are
  /// valid, sets `map`; the error otherwise, leaving `map` as it was.
  static MapError make(const std::array<double, 3>& translation,
                       const std::array<double, 3>& scale, AxisMap& map) {
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(scale[a]) || !std::isfinite(translation[a])) return MapError::non_finite;
    for (int a = 0; a < 3; ++a) {
      if (scale[a] == 0) return MapError::zero_scale;
      const double magnitude = std::fabs(scale[a]);
      if (magnitude < 0x1p-400 || magnitude > 0x1p400) return MapError::scale_out_of_range;
    }
    for (int a = 0; a < 3; ++a)
      if (std::fabs(translation[a]) > 0x1p400) return MapError::translation_out_of_range;
    map.translation_ = translation;
    map.scale_ = scale;
    return MapError::none;
  }

  /// World x_a of index-space u_a = 0 (OpenVDB's translation; for cells, voxel 0's centre).
  const std::array<double, 3>& translation() const { return translation_; }
  /// World length of one voxel edge along each axis, signed (OpenVDB's voxelSize, with sign).
  const std::array<double, 3>& scale() const { return scale_; }

 private:
  std::array<double, 3> translation_{0, 0, 0};
  std::array<double, 3> scale_{1, 1, 1};
};

}  // namespace celldda::world
