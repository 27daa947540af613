#pragma once
// Bounds on inputs that homap checks before any work (InputError, exit 2, beyond them). Each was measured
// against where the pipeline stops giving trustworthy answers; the numbers are in docs/limits.md.
namespace homap::limits {

/// Largest |coordinate| of a mesh vertex: Embree's single-precision closest-point queries fail from ~1e19,
/// cotan weights and masses overflow from ~1e70.
constexpr double kMaxCoordinate = 1e15;
/// Smallest bounding-box diagonal of a mesh: masses and cotan products underflow below ~1e-70.
constexpr double kMinExtent = 1e-15;
/// Every triangle angle must lie in [kMinAngle, π − kMinAngle] radians (|cot| <= 1e5): sharper triangles
/// make the cotan Laplacian indefinite in double precision. The reference meshes reach |cot| 34.
constexpr double kMinAngle = 1e-5;
/// Largest transport smoothness weight: beyond ~1e10 the fitting term drowns in the regularizer's rounding.
constexpr double kMaxSmoothness = 1e6;
/// Largest |entry| of a matching target C (a cohomology map that large is no homology map of surfaces
/// homap can represent): the solver's integer lattice arithmetic overflows from ~1e9.
constexpr double kMaxTargetEntry = 1e6;
/// Largest condition number of a matching Gram matrix.
constexpr double kMaxGramCondition = 1e12;

}  // namespace homap::limits
