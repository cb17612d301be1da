// The sphere kernel, written once over a lane pack (included only by
// sphere_kernel_scalar.cpp and sphere_kernel_avx2.cpp, inside their anonymous
// namespaces). The including file defines the pack P (a float, or 8 in an
// AVX register), its mask M and, before this file: bcast, loadp, storep,
// vsqrt, vmin, vmax, vfloor, vabs, select, mand, mor, any, bits, and the
// arithmetic and comparison operators. Every lane runs the same IEEE
// operations in the same order (no fused multiply-add: -ffp-contract=off), so
// the scalar and the AVX2 kernels agree bit for bit, lane for lane.

// No include guard and no includes: see above.

// sin and cos of x in [-pi, pi] (Cephes' sinf/cosf: Cody-Waite reduction to
// [-pi/4, pi/4], minimax polynomials; absolute error below 2e-7).
template <class P, class M>
inline void sk_sincos(P x, P& s, P& c) {
  const P j = vfloor(x * bcast(0.636619772367581343f) + bcast(0.5f));
  const P y = ((x - j * bcast(1.5703125f)) - j * bcast(4.837512969970703125e-4f)) - j * bcast(7.54978995489188216e-8f);
  const P z = y * y;
  const P sp = y + y * z * (bcast(-1.6666654611e-1f) + z * (bcast(8.3321608736e-3f) + z * bcast(-1.9515295891e-4f)));
  const P cp = bcast(1.0f) - bcast(0.5f) * z +
               z * z * (bcast(4.166664568298827e-2f) + z * (bcast(-1.388731625493765e-3f) + z * bcast(2.443315711809948e-5f)));
  const P aj = vabs(j);
  const M odd = mand(aj > bcast(0.5f), aj < bcast(1.5f));  // j = +-1: sin and cos swap
  const P s0 = select(odd, cp, sp), c0 = select(odd, sp, cp);
  const M neg_s = mor(j > bcast(1.5f), j < bcast(-0.5f));  // j in {2, -1, -2}
  const M neg_c = mor(j > bcast(0.5f), j < bcast(-1.5f));  // j in {1, 2, -2}
  s = select(neg_s, -s0, s0);
  c = select(neg_c, -c0, c0);
}

// Which lanes have a sphere of [begin, end) (world centres in work, 3 x W
// floats each; radii r_obs, margin included) that meets shape `sh`, among `cull`?
template <class P, class M, int W>
inline M sk_link_hits(const varm::detail::SkShape& sh, const float* work, const float* r_obs, int begin, int end,
                      M cull, M hit) {
  using namespace varm::detail;
  const float* p = sh.p;
  const P zero = bcast(0.0f);
  // The lanes whose sphere (centres at w, radius r) meets the shape's bounding sphere.
  const auto meets_bound = [&sh](const float* w, float r) {
    const P bdx = loadp(w) - bcast(sh.bound[0]), bdy = loadp(w + W) - bcast(sh.bound[1]),
            bdz = loadp(w + 2 * W) - bcast(sh.bound[2]);
    const P brr = bcast(r) + bcast(sh.bound[3]);
    return bdx * bdx + bdy * bdy + bdz * bdz <= brr * brr;
  };
  switch (sh.kind) {
    case kSkSphere: {
      const P cx = bcast(p[0]), cy = bcast(p[1]), cz = bcast(p[2]), R = bcast(p[3]);
      for (int i = begin; i < end; ++i) {
        const float* w = work + 3 * W * i;
        const P dx = loadp(w) - cx, dy = loadp(w + W) - cy, dz = loadp(w + 2 * W) - cz;
        const P rr = bcast(r_obs[i]) + R;
        hit = mor(hit, mand(cull, dx * dx + dy * dy + dz * dz <= rr * rr));
      }
      return hit;
    }
    case kSkBox: {
      // Squared distance from the centre to the box: sum of max(|local_i| - h_i, 0)^2.
      const P cx = bcast(p[0]), cy = bcast(p[1]), cz = bcast(p[2]);
      for (int i = begin; i < end; ++i) {
        const float* w = work + 3 * W * i;
        const M pre = mand(cull, meets_bound(w, r_obs[i]));
        if (!any(pre)) continue;
        const P vx = loadp(w) - cx, vy = loadp(w + W) - cy, vz = loadp(w + 2 * W) - cz;
        const P e0 = vmax(vabs(vx * bcast(p[3]) + vy * bcast(p[4]) + vz * bcast(p[5])) - bcast(p[12]), zero);
        const P e1 = vmax(vabs(vx * bcast(p[6]) + vy * bcast(p[7]) + vz * bcast(p[8])) - bcast(p[13]), zero);
        const P e2 = vmax(vabs(vx * bcast(p[9]) + vy * bcast(p[10]) + vz * bcast(p[11])) - bcast(p[14]), zero);
        const P r = bcast(r_obs[i]);
        hit = mor(hit, mand(pre, e0 * e0 + e1 * e1 + e2 * e2 <= r * r));
      }
      return hit;
    }
    case kSkCapsule: {
      const P ax = bcast(p[0]), ay = bcast(p[1]), az = bcast(p[2]);
      const P dx = bcast(p[3]), dy = bcast(p[4]), dz = bcast(p[5]), inv = bcast(p[6]), R = bcast(p[7]);
      for (int i = begin; i < end; ++i) {
        const float* w = work + 3 * W * i;
        const M pre = mand(cull, meets_bound(w, r_obs[i]));
        if (!any(pre)) continue;
        const P vx = loadp(w) - ax, vy = loadp(w + W) - ay, vz = loadp(w + 2 * W) - az;
        const P t = vmin(vmax((vx * dx + vy * dy + vz * dz) * inv, zero), bcast(1.0f));
        const P ex = vx - t * dx, ey = vy - t * dy, ez = vz - t * dz;
        const P rr = bcast(r_obs[i]) + R;
        hit = mor(hit, mand(pre, ex * ex + ey * ey + ez * ez <= rr * rr));
      }
      return hit;
    }
    case kSkCylinder: {
      const P cx = bcast(p[0]), cy = bcast(p[1]), cz = bcast(p[2]);
      const P ax = bcast(p[3]), ay = bcast(p[4]), az = bcast(p[5]), R = bcast(p[6]), H = bcast(p[7]);
      for (int i = begin; i < end; ++i) {
        const float* w = work + 3 * W * i;
        const M pre = mand(cull, meets_bound(w, r_obs[i]));
        if (!any(pre)) continue;
        const P vx = loadp(w) - cx, vy = loadp(w + W) - cy, vz = loadp(w + 2 * W) - cz;
        const P h = vx * ax + vy * ay + vz * az;
        const P wx = vx - h * ax, wy = vy - h * ay, wz = vz - h * az;
        const P er = vmax(vsqrt(wx * wx + wy * wy + wz * wz) - R, zero);
        const P eh = vmax(vabs(h) - H, zero);
        const P r = bcast(r_obs[i]);
        hit = mor(hit, mand(pre, er * er + eh * eh <= r * r));
      }
      return hit;
    }
    default: {  // kSkPlane
      const P nx = bcast(p[0]), ny = bcast(p[1]), nz = bcast(p[2]), off = bcast(p[3]);
      for (int i = begin; i < end; ++i) {
        const float* w = work + 3 * W * i;
        hit = mor(hit, mand(cull, loadp(w) * nx + loadp(w + W) * ny + loadp(w + 2 * W) * nz - off <= bcast(r_obs[i])));
      }
      return hit;
    }
  }
}

template <class P, class M, int W>
std::uint32_t sk_run(const varm::detail::SkModel& km, const float* q, std::uint32_t live, bool stop_any) {
  using namespace varm::detail;
  // World centres of the spheres (3 x W floats each), then of the link bounds.
  alignas(32) float work[3 * kSkMaxItems * W];
  const int num_spheres = km.link_begin[km.dof];
  float* bound_work = work + 3 * W * num_spheres;
  std::uint32_t hits = 0;
  auto done = [&](std::uint32_t h) { return stop_any ? (h & live) != 0 : (h & live) == live; };

  M hit = bcast(0.0f) < bcast(0.0f);  // no lane hit yet
  P R[9], t[3];
  for (int i = 0; i < 9; ++i) R[i] = bcast(i % 4 == 0 ? 1.0f : 0.0f);
  for (int i = 0; i < 3; ++i) t[i] = bcast(0.0f);
  for (int k = 0; k < km.dof; ++k) {
    const SkJoint& jt = km.joints[k];
    // F_k = F_{k-1} * T_k * motion_k(q_k): translation first (it uses R of F_{k-1}).
    P tn[3];
    for (int r = 0; r < 3; ++r)
      tn[r] = t[r] + (R[3 * r] * bcast(jt.t[0]) + R[3 * r + 1] * bcast(jt.t[1]) + R[3 * r + 2] * bcast(jt.t[2]));
    // G = R A'; a revolute joint then turns G's first two columns: G Rz(q).
    P Rn[9];
    if (jt.is_perm) {
      for (int col = 0; col < 3; ++col) {
        const P sg = bcast(jt.sign[col]);
        const int from = jt.perm[col];
        for (int r = 0; r < 3; ++r) Rn[3 * r + col] = R[3 * r + from] * sg;
      }
    } else {
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col)
          Rn[3 * r + col] =
              R[3 * r] * bcast(jt.A[col]) + R[3 * r + 1] * bcast(jt.A[3 + col]) + R[3 * r + 2] * bcast(jt.A[6 + col]);
    }
    const P qk = loadp(q + k * W);
    if (jt.prismatic) {
      for (int r = 0; r < 3; ++r)
        tn[r] = tn[r] + (R[3 * r] * bcast(jt.pa[0]) + R[3 * r + 1] * bcast(jt.pa[1]) + R[3 * r + 2] * bcast(jt.pa[2])) * qk;
    } else {
      P s, c;
      sk_sincos<P, M>(qk, s, c);
      for (int r = 0; r < 3; ++r) {
        const P g0 = Rn[3 * r], g1 = Rn[3 * r + 1];
        Rn[3 * r] = c * g0 + s * g1;
        Rn[3 * r + 1] = c * g1 - s * g0;
      }
    }
    for (int i = 0; i < 9; ++i) R[i] = Rn[i];
    for (int i = 0; i < 3; ++i) t[i] = tn[i];

    const int begin = km.link_begin[k], end = km.link_begin[k + 1];
    if (begin == end) continue;
    // The link's spheres and its bound in the world.
    for (int i = begin; i < end; ++i) {
      const float* c = km.local + 3 * i;
      const P cx = bcast(c[0]), cy = bcast(c[1]), cz = bcast(c[2]);
      float* w = work + 3 * W * i;
      storep(w, R[0] * cx + R[1] * cy + R[2] * cz + t[0]);
      storep(w + W, R[3] * cx + R[4] * cy + R[5] * cz + t[1]);
      storep(w + 2 * W, R[6] * cx + R[7] * cy + R[8] * cz + t[2]);
    }
    const float* b = km.bound + 5 * k;
    const P bx = R[0] * bcast(b[0]) + R[1] * bcast(b[1]) + R[2] * bcast(b[2]) + t[0];
    const P by = R[3] * bcast(b[0]) + R[4] * bcast(b[1]) + R[5] * bcast(b[2]) + t[1];
    const P bz = R[6] * bcast(b[0]) + R[7] * bcast(b[1]) + R[8] * bcast(b[2]) + t[2];
    float* bw = bound_work + 3 * W * k;
    storep(bw, bx);
    storep(bw + W, by);
    storep(bw + 2 * W, bz);

    // Against the shapes: the link's bound first (a lane that it clears is
    // cleared by every sphere of the link; the mask keeps the lanes exact).
    const P br = bcast(b[3]);
    for (int o = 0; o < km.n_shapes; ++o) {
      const SkShape& sh = km.shapes[o];
      M cull;
      if (sh.kind == kSkPlane) {
        cull = bx * bcast(sh.p[0]) + by * bcast(sh.p[1]) + bz * bcast(sh.p[2]) - bcast(sh.p[3]) <= br;
      } else {
        const P dx = bx - bcast(sh.bound[0]), dy = by - bcast(sh.bound[1]), dz = bz - bcast(sh.bound[2]);
        const P rr = br + bcast(sh.bound[3]);
        cull = dx * dx + dy * dy + dz * dz <= rr * rr;
      }
      if (!any(cull)) continue;
      hit = sk_link_hits<P, M, W>(sh, work, km.r_obs, begin, end, cull, hit);
      hits = bits(hit);
      if (done(hits)) return hits & live;
    }
    // Against the earlier links it is checked with.
    for (int lp = km.pairs_of_link[k]; lp < km.pairs_of_link[k + 1]; ++lp) {
      const SkLinkPair& pair = km.link_pairs[lp];
      const float* ow = bound_work + 3 * W * pair.a;
      const P dx = bx - loadp(ow), dy = by - loadp(ow + W), dz = bz - loadp(ow + 2 * W);
      const float pm = km.pair_margin[lp];
      const P rr = bcast(b[4] + km.bound[5 * pair.a + 4] + pm);
      const M cull = dx * dx + dy * dy + dz * dz <= rr * rr;
      if (!any(cull)) continue;
      for (int sp = pair.begin; sp < pair.end; ++sp) {
        const int i = km.sphere_pairs[2 * sp], j = km.sphere_pairs[2 * sp + 1];
        const float* wi = work + 3 * W * i;
        const float* wj = work + 3 * W * j;
        const P ex = loadp(wi) - loadp(wj), ey = loadp(wi + W) - loadp(wj + W), ez = loadp(wi + 2 * W) - loadp(wj + 2 * W);
        const P rs = bcast(km.r_self[i] + km.r_self[j] + pm);
        hit = mor(hit, mand(cull, ex * ex + ey * ey + ez * ez <= rs * rs));
      }
      hits = bits(hit);
      if (done(hits)) return hits & live;
    }
  }
  return hits & live;
}
