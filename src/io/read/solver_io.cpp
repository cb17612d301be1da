#include "varm/io/read/solver_io.hpp"

namespace varm::io {

SolverOptions read_solver_options(const Field& s) {
  SolverOptions o;
  s.allow_only({"decomposition", "rank_tolerance", "absolute_tolerance", "max_step_norm", "limits"});
  if (s.has("decomposition")) {
    const std::string v = s.optional("decomposition").as_choice({"qr", "lu", "svd"}, "qr, lu or svd");
    if (v == "qr") o.decomposition = RankDecomposition::ColumnPivotingQR;
    else if (v == "lu") o.decomposition = RankDecomposition::FullPivotingLU;
    else o.decomposition = RankDecomposition::Svd;
  }
  if (s.has("rank_tolerance")) {
    const Field t = s.optional("rank_tolerance");
    const double v = t.as_positive();
    if (v >= 1) t.fail("a relative tolerance 0 < t < 1", format_number(v));
    o.rank_tolerance = v;
  }
  if (s.has("absolute_tolerance")) o.absolute_tolerance = s.optional("absolute_tolerance").as_non_negative();
  if (s.has("max_step_norm")) o.max_step_norm = s.optional("max_step_norm").as_positive();
  if (s.has("limits")) {
    const std::string v =
        s.optional("limits").as_choice({"hard", "hold", "clamp", "off"}, "hard, hold, clamp or off");
    o.limits = v == "hard" ? LimitMode::Hard : v == "hold" ? LimitMode::Hold : v == "clamp" ? LimitMode::Clamp
                                                                                            : LimitMode::Off;
  }
  return o;
}

}  // namespace varm::io
