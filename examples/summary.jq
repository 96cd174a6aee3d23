# One line of `rwycap run --format json`: the wake table, the wind and its
# rule, the straight-in stream's mean pair separation, the capacity (the
# closed form beta_max) and what the replications landed and held, each
# with its 95% half-width.
def r1: (. * 10 | round) as $x | "\($x / 10 | floor).\($x % 10)";
"\(.params.wake), headwind \(.params.headwind) kt, \(.params.separation): "
+ "E[T_sep] \(.streams.straight_in.sep_mean_s | r1) s, capacity \(.theory.beta_max | r1) /h; "
+ "landed \(.throughput.mean | r1) +- \(.throughput.ci95 | r1) /h, "
+ "holding \(.mean_hold_s.mean | round) +- \(.mean_hold_s.ci95 | round) s"
