#pragma once
// The range and size of input that varm accepts (docs/INPUTS.md). Beyond
// these, a description or file is refused with an InputError (exit 2) that
// names the limit, rather than computed on with meaningless precision or
// unbounded time and memory.

#include <cstddef>

namespace varm {

/// Largest coordinate or length, in metres: obstacle coordinates and radii,
/// the base, link lengths (and their sum, the reach), point offsets and the
/// goal. Within it, the rounding of distances stays below 1e6 x 2.2e-16 =
/// 2.2e-10 m, far below any clearance that matters.
inline constexpr double kMaxCoordinate = 1e6;
/// " within ±1e6 m (the range of coordinates varm accepts)": for messages.
inline constexpr const char* kCoordinateRangeText = "within \u00b11e6 m (the range of coordinates varm accepts)";

/// Largest scenario or request file (or standard input), checked before parsing.
inline constexpr std::size_t kMaxInputBytes = 16u << 20;  // 16 MiB
/// Deepest nesting of lists and mappings (flow [ { or block indentation),
/// checked on the text before the (recursive) YAML parser sees it.
inline constexpr int kMaxNesting = 64;
/// Most YAML nodes (numbers, strings, lists, mappings) in one document,
/// counted while parsing, before the document is built.
inline constexpr std::size_t kMaxNodes = 500000;
/// Most obstacles in `obstacles:`, and vertices of one polygon or polyline,
/// and vertices over all obstacles.
inline constexpr std::size_t kMaxObstacles = 10000;
inline constexpr std::size_t kMaxObstacleVertices = 1000;
inline constexpr std::size_t kMaxTotalVertices = 100000;
/// Most triangles in one mesh file, and over all meshes of a scene.
inline constexpr std::size_t kMaxMeshTriangles = 1000000;
/// Largest mesh file, checked before it is parsed (a binary STL of
/// kMaxMeshTriangles triangles takes 50 MB).
inline constexpr std::size_t kMaxMeshFileBytes = 256u << 20;  // 256 MiB

/// Largest trajectory file (`simulation.follow`, CSV or JSON), checked before
/// it is read: some 250 s of a 7-joint arm at 1 kHz.
inline constexpr std::size_t kMaxTrajectoryFileBytes = 64u << 20;  // 64 MiB

}  // namespace varm
