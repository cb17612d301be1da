// The AVX2 kernel of SphereChecker: eight configurations at once, one per
// lane of a 256-bit register. This file alone is compiled with -mavx2 -mfma
// (CMakeLists.txt) and includes nothing with inline code but the intrinsics
// (see sphere_kernel.hpp); SphereChecker calls it only when
// __builtin_cpu_supports("avx2"). Elsewhere (not x86) it is empty.

#include <cstdint>

#include "sphere_kernel.hpp"

#if defined(__AVX2__)
#include <immintrin.h>

namespace {

struct V8 {
  __m256 v;
};
struct M8 {
  __m256 v;
};

inline V8 operator+(V8 a, V8 b) { return {_mm256_add_ps(a.v, b.v)}; }
inline V8 operator-(V8 a, V8 b) { return {_mm256_sub_ps(a.v, b.v)}; }
inline V8 operator*(V8 a, V8 b) { return {_mm256_mul_ps(a.v, b.v)}; }
inline V8 operator-(V8 a) { return {_mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f))}; }
inline M8 operator<(V8 a, V8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)}; }
inline M8 operator<=(V8 a, V8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)}; }
inline M8 operator>(V8 a, V8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)}; }
inline V8 bcast(float v) { return {_mm256_set1_ps(v)}; }
inline V8 loadp(const float* p) { return {_mm256_loadu_ps(p)}; }
inline void storep(float* p, V8 v) { _mm256_storeu_ps(p, v.v); }
inline V8 vsqrt(V8 v) { return {_mm256_sqrt_ps(v.v)}; }
inline V8 vmin(V8 a, V8 b) { return {_mm256_min_ps(a.v, b.v)}; }
inline V8 vmax(V8 a, V8 b) { return {_mm256_max_ps(a.v, b.v)}; }
inline V8 vfloor(V8 v) { return {_mm256_floor_ps(v.v)}; }
inline V8 vabs(V8 v) { return {_mm256_andnot_ps(_mm256_set1_ps(-0.0f), v.v)}; }
inline V8 select(M8 m, V8 a, V8 b) { return {_mm256_blendv_ps(b.v, a.v, m.v)}; }
inline M8 mand(M8 a, M8 b) { return {_mm256_and_ps(a.v, b.v)}; }
inline M8 mor(M8 a, M8 b) { return {_mm256_or_ps(a.v, b.v)}; }
inline bool any(M8 m) { return _mm256_movemask_ps(m.v) != 0; }
inline std::uint32_t bits(M8 m) { return static_cast<std::uint32_t>(_mm256_movemask_ps(m.v)); }

#include "sphere_kernel_impl.hpp"

}  // namespace

namespace varm::detail {

std::uint32_t sphere_kernel_avx2(const SkModel& model, const float* q, std::uint32_t live, bool stop_any) {
  return sk_run<V8, M8, 8>(model, q, live & 0xffu, stop_any);
}

}  // namespace varm::detail
#endif
