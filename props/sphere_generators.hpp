// RapidCheck generators for the ray/sphere decisions (celldda/points/sphere_hit.hpp): balls
// centred on and beside cell and node boundaries (half-integers and integers), radii from
// 2^-60 to six voxels, and rays built to be nearly tangent, to pass through the centre, to
// start on or just off the surface, or aimed near the ball; second balls that tie with the
// first (mirror images across an axis-parallel ray, the same ball) or sit about a point of the
// ray. Randomness only from RapidCheck's seed.
#pragma once

#include <rapidcheck.h>

#include <ostream>

#include "celldda/points/sphere_hit.hpp"
#include "celldda/ray.hpp"

namespace celldda::points {

/// A ball as its four hex floats: centre and radius.
void showValue(const Sphere& sphere, std::ostream& os);

}  // namespace celldda::points

namespace celldda::props {

/// A ball: centre on, beside or between integers and half-integers in [-8, 8]; a radius.
rc::Gen<points::Sphere> boundary_sphere();

/// A ray for `sphere`: nearly tangent, through its centre, from its surface, or aimed at it.
rc::Gen<Ray<double>> ray_for_sphere(const points::Sphere& sphere);

/// A second ball for `ray`: a tie with `first` (its mirror image when the ray is parallel
/// to an axis, or `first` itself), another radius about the same centre, or a ball about a
/// point of the ray.
rc::Gen<points::Sphere> second_sphere(const Ray<double>& ray, const points::Sphere& first);

}  // namespace celldda::props
