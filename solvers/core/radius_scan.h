// The inner loop of the neighbour search: which of a run of candidate points lie strictly within a
// radius of a query point. The grid gathers the candidates of a query's 3x3x3 cell block into one
// contiguous run (about 190-220 points at h = 2 spacings) and calls this once per query, so this
// loop is where the search spends its time (87 % of it, before it was vectorised, in a perf
// profile of bench_wcsph's 60 K neighbour stage, 1 thread).
//
// Two implementations that give identical lists, bit for bit: a scalar one (any CPU) and an
// AVX-512 one, 8 candidates per instruction, used when the build targets a CPU with AVX-512F and VL
// (WAKE_NATIVE on this project's machines). Both compute the squared distance as
// fma(dz, dz, fma(dx, dx, dy * dy)) with d = p - q, so a pair at the radius is decided the same
// way by either; the test (tests/core/radius_scan_test.cpp) checks that on lattices full of pairs
// at exactly the radius.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define WAKE_RADIUS_SCAN_AVX512 1
#endif

namespace wake::radius_scan {

// Sorted points in structure-of-arrays form: coordinates in m, and the caller's index of each.
struct SortedPoints {
  const double* x;
  const double* y;
  const double* z;
  const std::uint32_t* index;
};

// The vector path writes whole groups of 8 indices: dst needs room for this many entries beyond
// count + (end - begin).
constexpr std::size_t kSlack = 8;

inline double squaredDistance(double dx, double dy, double dz) {
  // The explicit fma wherever the CPU has one (every AVX-512 CPU does; clang does not define
  // __FP_FAST_FMA even then, so that macro alone would not do).
#if defined(WAKE_RADIUS_SCAN_AVX512) || defined(__FMA__) || defined(__FP_FAST_FMA)
  return std::fma(dz, dz, std::fma(dx, dx, dy * dy));
#else
  // Without a hardware fma std::fma is a slow library call; the vector path is not built then,
  // so the two-way agreement above does not arise.
  return dz * dz + (dx * dx + dy * dy);
#endif
}

// Appends p.index[k] for every k in [begin, end) with |p_k - q|^2 < r2 to dst[count..) and returns
// the new count. Scalar: writes every candidate and advances only past the neighbours, because the
// test is ~15 % true in no predictable pattern and a branch would mispredict often.
inline std::size_t appendWithinScalar(const SortedPoints& p, std::uint32_t begin, std::uint32_t end,
                                      double qx, double qy, double qz, double r2,
                                      std::uint32_t* dst, std::size_t count) {
  for (std::uint32_t k = begin; k < end; ++k) {
    dst[count] = p.index[k];
    count += squaredDistance(p.x[k] - qx, p.y[k] - qy, p.z[k] - qz) < r2 ? 1 : 0;
  }
  return count;
}

#ifdef WAKE_RADIUS_SCAN_AVX512
// The lanes of an 8-wide step that hold data when `left` elements remain (all 8 from 8 on).
inline __mmask8 laneMask8(std::uint32_t left) {
  return left >= 8 ? __mmask8(0xFF) : __mmask8((1u << left) - 1u);
}
#endif

// As appendWithinScalar; with AVX-512, 8 candidates at a time: masked loads (the lanes past `end`
// are neither read nor faulted), one compare, the hits compressed into a register and stored as 8
// indices of which the first popcount are kept.
inline std::size_t appendWithin(const SortedPoints& p, std::uint32_t begin, std::uint32_t end,
                                double qx, double qy, double qz, double r2, std::uint32_t* dst,
                                std::size_t count) {
#ifdef WAKE_RADIUS_SCAN_AVX512
  const __m512d vx = _mm512_set1_pd(qx), vy = _mm512_set1_pd(qy), vz = _mm512_set1_pd(qz);
  const __m512d vr2 = _mm512_set1_pd(r2);
  for (std::uint32_t k = begin; k < end; k += 8) {
    const __mmask8 live = laneMask8(end - k);
    const __m512d dx = _mm512_sub_pd(_mm512_maskz_loadu_pd(live, p.x + k), vx);
    const __m512d dy = _mm512_sub_pd(_mm512_maskz_loadu_pd(live, p.y + k), vy);
    const __m512d dz = _mm512_sub_pd(_mm512_maskz_loadu_pd(live, p.z + k), vz);
    const __m512d d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy)));
    const __mmask8 hit = _mm512_mask_cmp_pd_mask(live, d2, vr2, _CMP_LT_OQ);
    const __m256i idx = _mm256_maskz_loadu_epi32(live, p.index + k);
    // Compress into a register, then store: the memory form of vpcompressd is slow on Zen 4.
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + count),
                        _mm256_maskz_compress_epi32(hit, idx));
    count += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(hit)));
  }
  return count;
#else
  return appendWithinScalar(p, begin, end, qx, qy, qz, r2, dst, count);
#endif
}

// Whether appendWithin uses the AVX-512 path in this build (reported by the benchmark).
constexpr bool vectorised() {
#ifdef WAKE_RADIUS_SCAN_AVX512
  return true;
#else
  return false;
#endif
}

}  // namespace wake::radius_scan
