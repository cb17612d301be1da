#include "varm/planning/rrt_connect.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "varm/error.hpp"

namespace varm {
namespace {

// xoshiro256** (Blackman and Vigna), seeded by splitmix64: the same numbers
// from a seed in any process and with any standard library.
class RrtRandom {
 public:
  explicit RrtRandom(std::uint64_t seed) {
    for (std::uint64_t& w : s_) {
      seed += 0x9e3779b97f4a7c15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      w = z ^ (z >> 31);
    }
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [0, n) for n >= 1.
  int below(int n) { return std::min(n - 1, static_cast<int>(unit() * n)); }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

// Throws InputError naming `field` (its index 1-based when >= 0) unless q
// has m finite values; builds no string unless it throws (a warm search
// allocates nothing).
void rrt_require_size(const Eigen::VectorXd& q, int m, const char* field, int index = -1) {
  if (q.size() == m && q.allFinite()) return;
  const std::string name = index < 0 ? std::string(field) : std::string(field) + "[" + std::to_string(index + 1) + "]";
  throw InputError(name, std::to_string(m) + " finite joint values", std::to_string(q.size()) + " values");
}

// The plain double scan of detail::nearest_node.
int nearest_exact(const double* nodes, int n, int m, const double* x, double& d2) {
  const double* node = nodes;
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  // The sum over the first half of the joints first: a node already as
  // far as the best one is passed over (the terms are >= 0, in the same
  // order, so the same node wins as with the whole sum).
  const int half = (m + 1) / 2;
  for (int i = 0; i < n; ++i, node += m) {
    double d = 0.0;
    for (int k = 0; k < half; ++k) {
      const double e = node[k] - x[k];
      d += e * e;
    }
    if (!(d < best_d2)) continue;
    for (int k = half; k < m; ++k) {
      const double e = node[k] - x[k];
      d += e * e;
    }
    if (d < best_d2) best_d2 = d, best = i;
  }
  d2 = best_d2;
  return best;
}

// Room for `cap` nodes in a tree's per-node arrays (RrtWorkspace::Tree),
// `blocked` floats in its float copy, nothing filled.
template <class Tree>
void reserve_nodes(Tree& t, size_t cap, size_t blocked) {
  t.parent.reserve(cap);
  t.root.reserve(cap);
  t.clearance.reserve(cap);
  t.d2f.reserve(cap);
  t.qf.reserve(blocked);
}

// Below this many nodes the double scan alone (as fast).
constexpr int kFloatScanMin = 48;
// |values| up to this in the float scan (its squares stay far from float's range).
constexpr double kFloatScanMaxAbs = 1e6;

}  // namespace

namespace detail {

int nearest_node(const double* nodes, const float* blocked, int n, int m, double max_abs, const double* x,
                 float* scratch, double& d2) {
  if (n <= 0) {
    d2 = std::numeric_limits<double>::infinity();
    return -1;
  }
  double a = max_abs;
  for (int k = 0; k < m; ++k) a = std::max(a, std::abs(x[k]));
  if (blocked == nullptr || n < kFloatScanMin || !(a <= kFloatScanMaxAbs) || m > 64) return nearest_exact(nodes, n, m, x, d2);
  constexpr int B = kNearestBlock;
  float xf[64];
  for (int k = 0; k < m; ++k) xf[k] = static_cast<float>(x[k]);
  // Pass 1: every node's float distance, B nodes at a time (the inner loop vectorizes).
  float least = std::numeric_limits<float>::infinity();
  const int blocks = (n + B - 1) / B;
  for (int blk = 0; blk < blocks; ++blk) {
    const float* base = blocked + static_cast<size_t>(blk) * static_cast<size_t>(m) * B;
    float acc[B] = {};
    for (int k = 0; k < m; ++k) {
      const float xk = xf[k];
      const float* col = base + k * B;
      for (int l = 0; l < B; ++l) {
        const float e = col[l] - xk;
        acc[l] += e * e;
      }
    }
    float* out = scratch + blk * B;
    const int live = std::min(B, n - blk * B);
    if (live == B) {  // a whole block: a fixed-size store, not a memcpy call of `live` floats
      for (int l = 0; l < B; ++l) {
        out[l] = acc[l];
        least = std::min(least, acc[l]);
      }
      continue;
    }
    for (int l = 0; l < live; ++l) {
      out[l] = acc[l];
      least = std::min(least, acc[l]);
    }
  }
  // Each float distance is within rho of the exact one (rounding each value
  // to float, the difference, the square and the sum: about (4 m^2 + 16 m)
  // 2^-24 A^2, taken larger): every exact minimum is within 2 rho of the
  // least float distance. Pass 2: the exact distances of those, in order.
  const double md = static_cast<double>(m);
  const double rho = 1.01 * (4 * md * md + 24 * md + 8) * std::ldexp(1.0, -24) * a * a + 1e-30;
  const double limit = static_cast<double>(least) + 2 * rho;
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    if (!(static_cast<double>(scratch[i]) <= limit)) continue;
    const double* node = nodes + static_cast<size_t>(i) * static_cast<size_t>(m);
    double d = 0.0;
    for (int k = 0; k < m; ++k) {
      const double e = node[k] - x[k];
      d += e * e;
    }
    if (d < best_d2) best_d2 = d, best = i;
  }
  d2 = best_d2;
  return best;
}

}  // namespace detail

// (The messages are built only when a check fails: a warm search allocates nothing.)
void validate(const RrtConnectOptions& o) {
  if (!(o.range > 0 && std::isfinite(o.range))) require(false, "global", "range", "a positive number of rad", o.range);
  if (o.max_iterations < 0)
    require(false, "global", "max_iterations", "an integer >= 0 (0: no limit)", static_cast<double>(o.max_iterations));
}

void validate(const ShortcutOptions& o) {
  if (o.max_attempts < 0) require(false, "global", "shortcut_attempts", "a non-negative count", o.max_attempts);
  if (o.stall_attempts < 1) require(false, "global", "shortcut_stall_attempts", "a positive count", o.stall_attempts);
}

std::string to_string(RrtStatus s) {
  switch (s) {
    case RrtStatus::Solved: return "solved";
    case RrtStatus::IterationLimit: return "iteration_limit";
    case RrtStatus::TimeLimit: return "time_limit";
    case RrtStatus::StartInvalid: return "start_invalid";
    case RrtStatus::NoValidGoal: return "no_valid_goal";
  }
  return "unknown";
}

RrtWorkspace::RrtWorkspace(int dof, int capacity)
    : dof_(dof), path_(dof, 2 * std::max(capacity, 2)), sample_(dof), next_(dof), p1_(dof), p2_(dof) {
  if (dof < 1) throw InputError("dof", "at least 1 joint", std::to_string(dof));
  const int cap = std::max(capacity, 2);
  // The per-node arrays are reserved, not filled: a node's entries are set
  // (add) within the capacity, so that a search touches only the memory of
  // the nodes it makes (a fresh page costs a fault; most plans make a few
  // hundred nodes of the 4096).
  for (Tree& t : tree_) {
    t.q.resize(dof, cap);  // not initialized: not touched
    reserve_nodes(t, static_cast<size_t>(cap), blocked_size(cap));
  }
}

size_t RrtWorkspace::blocked_size(Eigen::Index capacity) const {
  constexpr Eigen::Index B = detail::kNearestBlock;
  return static_cast<size_t>((capacity + B - 1) / B * B * dof_);
}

void RrtWorkspace::grow(Tree& t) {
  const Eigen::Index cap = 2 * t.q.cols();
  t.q.conservativeResize(Eigen::NoChange, cap);
  reserve_nodes(t, static_cast<size_t>(cap), blocked_size(cap));  // whole blocks: the nodes keep their places
}

void RrtWorkspace::reserve_path(int n) {
  if (path_.cols() < n) path_.conservativeResize(Eigen::NoChange, std::max<Eigen::Index>(n, 2 * path_.cols()));
}

std::vector<Eigen::VectorXd> RrtWorkspace::path() const {
  std::vector<Eigen::VectorXd> p;
  p.reserve(static_cast<size_t>(path_size_));
  for (int i = 0; i < path_size_; ++i) p.emplace_back(path_.col(i));
  return p;
}

void RrtWorkspace::set_path(const std::vector<Eigen::VectorXd>& path) {
  if (path.empty()) throw InputError("path", "at least one waypoint", "none");
  for (size_t i = 0; i < path.size(); ++i) rrt_require_size(path[i], dof_, "path", static_cast<int>(i));
  reserve_path(static_cast<int>(path.size()) + 1);
  for (size_t i = 0; i < path.size(); ++i) path_.col(static_cast<Eigen::Index>(i)) = path[i];
  path_size_ = static_cast<int>(path.size());
}

double RrtWorkspace::path_length() const {
  double l = 0.0;
  for (int i = 0; i + 1 < path_size_; ++i) l += (path_.col(i + 1) - path_.col(i)).norm();
  return l;
}

// One search: the two trees of ws, extended and connected (Kuffner and
// LaValle 2000, EXTEND and CONNECT).
struct RrtSearch {
  enum class Extend { Trapped, Advanced, Reached };
  MotionChecker& checker;
  RrtWorkspace& ws;
  double range;

  void add(RrtWorkspace::Tree& t, const Eigen::VectorXd& q, int parent, int root, double clearance) {
    if (t.size == t.q.cols()) ws.grow(t);  // only past the capacity
    const auto i = static_cast<size_t>(t.size);
    constexpr int B = detail::kNearestBlock;
    const int m = ws.dof_;
    // Within the reserved capacity: these allocate nothing.
    if (t.parent.size() <= i) {
      t.parent.resize(i + 1);
      t.root.resize(i + 1);
      t.clearance.resize(i + 1);
      t.d2f.resize(i + 1);
    }
    const size_t blocked = (i / B + 1) * static_cast<size_t>(m) * B;
    if (t.qf.size() < blocked) t.qf.resize(blocked);
    t.q.col(t.size) = q;
    t.parent[i] = parent;
    t.root[i] = root;
    t.clearance[i] = clearance;
    float* block = t.qf.data() + static_cast<size_t>(t.size / B) * static_cast<size_t>(m) * B + t.size % B;
    for (int k = 0; k < m; ++k) {
      block[k * B] = static_cast<float>(q[k]);
      t.max_abs = std::max(t.max_abs, std::abs(q[k]));
    }
    ++t.size;
  }

  // The node of t nearest q (squared Euclidean distance: the float scan of
  // detail::nearest_node, decided in double), and that distance squared.
  int nearest(RrtWorkspace::Tree& t, const Eigen::VectorXd& q, double& d2) const {
    const int i = detail::nearest_node(t.q.data(), t.qf.data(), t.size, ws.dof_, t.max_abs, q.data(), t.d2f.data(), d2);
    return std::max(i, 0);
  }

  // EXTEND: a step of at most `range` from the node nearest `target` toward
  // it; `reached` is the node at `target` (Reached) or the new one (Advanced).
  Extend extend(RrtWorkspace::Tree& t, const Eigen::VectorXd& target, int& reached) {
    double d2 = 0.0;
    const int near = nearest(t, target, d2);
    if (d2 == 0.0) {
      reached = near;
      return Extend::Reached;
    }
    const double d = std::sqrt(d2);
    const bool whole = d <= range;
    if (whole) ws.next_ = target;
    else ws.next_ = t.q.col(near) + (target - t.q.col(near)) * (range / d);
    // The edge in the direction the path takes it (check_path's verdict on
    // a piece may differ from the reversed piece's): from the node in the
    // start tree, toward the node in the goal tree. The node's clearance is kept.
    ws.p1_ = t.q.col(near);
    double c = 0.0;
    if (&t == &ws.tree_[0]) {
      if (!checker.motion_valid(ws.p1_, t.clearance[static_cast<size_t>(near)], ws.next_, &c)) return Extend::Trapped;
    } else {
      c = checker.screened_clearance(ws.next_);
      if (!checker.valid_clearance(c) || !checker.piece_valid(ws.next_, c, ws.p1_)) return Extend::Trapped;
    }
    add(t, ws.next_, near, t.root[static_cast<size_t>(near)], c);
    reached = t.size - 1;
    return whole ? Extend::Reached : Extend::Advanced;
  }

  // CONNECT: extensions toward `target` until it is reached or trapped.
  Extend connect(RrtWorkspace::Tree& t, const Eigen::VectorXd& target, int& reached) {
    for (;;) {
      const Extend e = extend(t, target, reached);
      if (e != Extend::Advanced) return e;
      if (checker.deadline().expired()) return Extend::Trapped;
    }
  }

  // The path: the start tree from its root to node `a`, then the goal tree
  // from node `b` (at the same configuration as a) to its root.
  void extract(int a, int b) {
    const RrtWorkspace::Tree& s = ws.tree_[0];
    const RrtWorkspace::Tree& g = ws.tree_[1];
    int n = 0;
    for (int i = a; i >= 0; i = s.parent[static_cast<size_t>(i)]) ++n;
    for (int i = g.parent[static_cast<size_t>(b)]; i >= 0; i = g.parent[static_cast<size_t>(i)]) ++n;
    ws.reserve_path(n + 1);
    int count_a = 0;
    for (int i = a; i >= 0; i = s.parent[static_cast<size_t>(i)]) ++count_a;
    int k = count_a;  // the start tree backwards from a into columns [0, count_a)
    for (int i = a; i >= 0; i = s.parent[static_cast<size_t>(i)]) ws.path_.col(--k) = s.q.col(i);
    k = count_a;
    for (int i = g.parent[static_cast<size_t>(b)]; i >= 0; i = g.parent[static_cast<size_t>(i)])
      ws.path_.col(k++) = g.q.col(i);
    ws.path_size_ = n;
  }
};

RrtResult rrt_connect(MotionChecker& checker, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                      const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals,
                      const RrtConnectOptions& o, std::uint64_t seed, RrtWorkspace& ws, const Deadline& deadline) {
  validate(o);
  const int m = checker.dof();
  if (ws.dof() != m) throw InputError("workspace", std::to_string(m) + " joints", std::to_string(ws.dof()));
  // Sizes first (a goal's is read below).
  rrt_require_size(lower, m, "lower");
  rrt_require_size(upper, m, "upper");
  if (!(lower.array() <= upper.array()).all())
    throw InputError("upper", "bounds at least the lower ones", "a bound below its lower one");
  rrt_require_size(start, m, "start");
  for (size_t i = 0; i < goals.size(); ++i) rrt_require_size(goals[i], m, "goals", static_cast<int>(i));
  const Deadline saved = checker.deadline();
  checker.set_deadline(saved.sooner(deadline));
  struct Restore {  // the checker's deadline as it was
    MotionChecker& c;
    Deadline d;
    ~Restore() { c.set_deadline(d); }
  } restore{checker, saved};

  RrtResult r;
  ws.path_size_ = 0;
  RrtWorkspace::Tree& s = ws.tree_[0];
  RrtWorkspace::Tree& g = ws.tree_[1];
  s.size = g.size = 0;
  s.max_abs = g.max_abs = 0.0;
  RrtSearch search{checker, ws, o.range};
  // The roots' clearances screened as the other nodes' (NaN when the
  // spheres accept the configuration: a motion from it then skips that test).
  const double cs = checker.screened_clearance(start);
  if (!checker.valid_clearance(cs)) {
    r.status = RrtStatus::StartInvalid;
    return r;
  }
  search.add(s, start, -1, 0, cs);
  int nearest_goal = -1;
  double nearest_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < goals.size(); ++i) {
    const double c = checker.screened_clearance(goals[i]);
    if (!checker.valid_clearance(c)) continue;
    search.add(g, goals[i], -1, static_cast<int>(i), c);
    const double d2 = (goals[i] - start).squaredNorm();
    if (d2 < nearest_d2) nearest_d2 = d2, nearest_goal = g.size - 1;
  }
  const auto done = [&](RrtStatus st) {
    r.status = st;
    r.nodes = s.size + g.size;
    return r;
  };
  if (g.size == 0) return done(RrtStatus::NoValidGoal);
  const auto solved = [&](int a, int b) {
    search.extract(a, b);
    r.goal_index = g.root[static_cast<size_t>(b)];
    return done(RrtStatus::Solved);
  };
  // The straight motion to the nearest goal first: often free.
  {
    ws.p2_ = g.q.col(nearest_goal);
    if (checker.motion_valid(start, cs, ws.p2_)) {
      search.add(s, ws.p2_, 0, 0, g.clearance[static_cast<size_t>(nearest_goal)]);
      return solved(s.size - 1, nearest_goal);
    }
  }
  RrtRandom rng(seed);
  const Eigen::VectorXd& lo = lower;
  bool a_is_start = true;
  while (o.max_iterations == 0 || r.iterations < o.max_iterations) {
    if (checker.deadline().expired()) return done(RrtStatus::TimeLimit);
    ++r.iterations;
    for (int k = 0; k < m; ++k) ws.sample_[k] = lo[k] + (upper[k] - lo[k]) * rng.unit();
    RrtWorkspace::Tree& ta = a_is_start ? s : g;
    RrtWorkspace::Tree& tb = a_is_start ? g : s;
    int na = -1;
    if (search.extend(ta, ws.sample_, na) != RrtSearch::Extend::Trapped) {
      // The new node's configuration: its column may move if tb grows, not ta's.
      ws.sample_ = ta.q.col(na);
      int nb = -1;
      if (search.connect(tb, ws.sample_, nb) == RrtSearch::Extend::Reached)
        return a_is_start ? solved(na, nb) : solved(nb, na);
    }
    a_is_start = !a_is_start;
  }
  return done(RrtStatus::IterationLimit);
}

// The shortcutting of ws's path (columns 0 .. n-1).
struct PathShortcutter {
  MotionChecker& checker;
  RrtWorkspace& ws;

  Eigen::Ref<Eigen::VectorXd> at(int i) { return ws.path_.col(i); }

  // Removes waypoints i+1 .. j-1 (i < j).
  void remove_between(int i, int j) {
    const int gap = j - i - 1;
    if (gap <= 0) return;
    for (int k = j; k < ws.path_size_; ++k) ws.path_.col(k - gap) = ws.path_.col(k);
    ws.path_size_ -= gap;
  }

  // Waypoints i+1 .. j (i < j) give way to p1, p2.
  void replace_by_two(int i, int j) {
    const int old_inner = j - i;  // columns i+1 .. j
    const int delta = 2 - old_inner;
    const int n = ws.path_size_;
    if (delta > 0) {
      ws.reserve_path(n + delta);
      for (int k = n - 1; k > j; --k) ws.path_.col(k + delta) = ws.path_.col(k);
    } else if (delta < 0) {
      for (int k = j + 1; k < n; ++k) ws.path_.col(k + delta) = ws.path_.col(k);
    }
    ws.path_.col(i + 1) = ws.p1_;
    ws.path_.col(i + 2) = ws.p2_;
    ws.path_size_ = n + delta;
  }

  double piece(int i) const { return (ws.path_.col(i + 1) - ws.path_.col(i)).norm(); }
};

ShortcutResult shortcut_path(MotionChecker& checker, RrtWorkspace& ws, const ShortcutOptions& o,
                             std::uint64_t seed, const Deadline& deadline) {
  validate(o);
  if (ws.dof() != checker.dof())
    throw InputError("workspace", std::to_string(checker.dof()) + " joints", std::to_string(ws.dof()));
  const Deadline saved = checker.deadline();
  checker.set_deadline(saved.sooner(deadline));
  struct Restore {
    MotionChecker& c;
    Deadline d;
    ~Restore() { c.set_deadline(d); }
  } restore{checker, saved};
  ShortcutResult r;
  r.length_before = r.length_after = ws.path_length();
  PathShortcutter sc{checker, ws};
  RrtRandom rng(seed);
  // Only a gain this large counts (rounding must not let the length creep up).
  constexpr double kMinGain = 1e-9;
  int stall = 0;
  double length = r.length_before;  // of the path now
  Eigen::VectorXd& a = ws.next_;  // a copy of a waypoint (motion_valid takes vectors)
  Eigen::VectorXd& b = ws.sample_;
  while (r.attempts < o.max_attempts && ws.path_size_ > 2 && stall < o.stall_attempts) {
    if (checker.deadline().expired()) {
      r.time_limited = true;
      break;
    }
    ++r.attempts;
    ++stall;
    const int n = ws.path_size_;
    if (rng.unit() < 0.5) {
      // Vertex reduction: waypoints i and j >= i + 2 joined.
      const int i = rng.below(n - 2);
      const int j = i + 2 + rng.below(n - i - 2);
      double old_len = 0.0;
      for (int k = i; k < j; ++k) old_len += sc.piece(k);
      a = sc.at(i);
      b = sc.at(j);
      const double new_len = (b - a).norm();
      if (!(new_len < old_len - kMinGain)) continue;
      if (!checker.inner_clear(a, b, ws.p1_) || !checker.motion_valid(a, b)) continue;
      sc.remove_between(i, j);
    } else {
      // A shortcut between two random points of the path (by length), on
      // pieces i < j: p1 on piece i, p2 on piece j.
      length = ws.path_length();
      double t1 = rng.unit() * length, t2 = rng.unit() * length;
      if (t1 > t2) std::swap(t1, t2);
      int i = 0, j = 0;
      double s1 = 0.0, s2 = 0.0, acc = 0.0;
      for (int k = 0; k + 1 < n; ++k) {
        const double l = sc.piece(k);
        if (t1 >= acc && t1 < acc + l) i = k, s1 = (t1 - acc) / l;
        if (t2 >= acc && t2 < acc + l) j = k, s2 = (t2 - acc) / l;
        acc += l;
      }
      if (i >= j) continue;
      ws.p1_ = sc.at(i) + s1 * (sc.at(i + 1) - sc.at(i));
      ws.p2_ = sc.at(j) + s2 * (sc.at(j + 1) - sc.at(j));
      double old_len = (sc.at(i + 1) - ws.p1_).norm() + (ws.p2_ - sc.at(j)).norm();
      for (int k = i + 1; k < j; ++k) old_len += sc.piece(k);
      const double mid = (ws.p2_ - ws.p1_).norm();
      const double gain = old_len - mid;
      if (!(gain > kMinGain)) continue;
      // Every new piece: p1 -> p2 first (the one that fails most), then the
      // two parts of the old pieces (a part of a piece that passed need not
      // pass check_piece itself: its samples differ).
      if (!checker.inner_clear(ws.p1_, ws.p2_, a) || !checker.motion_valid(ws.p1_, ws.p2_)) continue;
      a = sc.at(i);
      if (!checker.motion_valid(a, ws.p1_)) continue;
      b = sc.at(j + 1);
      if (!checker.motion_valid(ws.p2_, b)) continue;
      sc.replace_by_two(i, j);
    }
    ++r.accepted;
    stall = 0;
  }
  r.length_after = ws.path_length();
  return r;
}

}  // namespace varm
