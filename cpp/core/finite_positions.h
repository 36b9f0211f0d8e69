#pragma once
// The positions policy: every position an object holds is finite. NaN and
// inf coordinates are refused where positions are set (from_arrays,
// set_points, update(GEOMETRY), set_array "points"), on every object a
// registered function is given, and on what a change produces
// (BackupStore::apply), so no kernel sees one. Readers keep such files'
// data and warn (mesh readers: file_common/mesh_result.cpp): the object can be shown, and
// fixed from Python, but not processed until it is.
//
// A type's positions are its array slot named kPositionsArray (TypeHooks::
// arrays), float64 of shape (n, 3): meshes', point clouds' and volume
// meshes' "points".
#include <cstddef>
#include <string>

namespace of {

class DataObject;

// "" when all 3 * n coordinates at xyz are finite, else how many positions
// are not and the first: "2 of 35947 vertices have non-finite positions
// (the first: vertex 3 at (nan, 0, 1))". element names one.
std::string positions_problem(const double* xyz, size_t n, const char* element = "vertex");

// positions_problem() of obj's positions ("" for a type without them).
std::string nonfinite_positions_of(const DataObject& obj);
// Throws InvalidInput "<what> <problem>; positions must be finite ..." when
// obj's positions are not all finite.
void require_finite_positions(const DataObject& obj, const std::string& what);

// The array name under which types keep their positions (set_array checks it).
inline constexpr const char* kPositionsArray = "points";

}  // namespace of
