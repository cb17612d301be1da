// The portable kernel of SphereChecker: one configuration at a time (W = 1),
// the same code as the AVX2 kernel over a plain float (sphere_kernel_impl.hpp).

#include <cmath>
#include <cstdint>

#include "sphere_kernel.hpp"

namespace {

inline float bcast(float v) { return v; }
inline float loadp(const float* p) { return *p; }
inline void storep(float* p, float v) { *p = v; }
inline float vsqrt(float v) { return std::sqrt(v); }
// As _mm256_min_ps and _mm256_max_ps: the second operand when they compare false.
inline float vmin(float a, float b) { return a < b ? a : b; }
inline float vmax(float a, float b) { return a > b ? a : b; }
inline float vfloor(float v) { return std::floor(v); }
inline float vabs(float v) { return std::fabs(v); }
inline float select(bool m, float a, float b) { return m ? a : b; }
inline bool mand(bool a, bool b) { return a && b; }
inline bool mor(bool a, bool b) { return a || b; }
inline bool any(bool m) { return m; }
inline std::uint32_t bits(bool m) { return m ? 1u : 0u; }

#include "sphere_kernel_impl.hpp"

}  // namespace

namespace varm::detail {

std::uint32_t sphere_kernel_scalar(const SkModel& model, const float* q, std::uint32_t live, bool stop_any) {
  return sk_run<float, bool, 1>(model, q, live & 1u, stop_any);
}

}  // namespace varm::detail
