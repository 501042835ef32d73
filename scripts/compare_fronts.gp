# Two designs' Pareto fronts in one figure: every 2-D projection, design A as circles, design B
# as triangles. Called by `tradeoff compare`, in DIR/figures, as
#   gnuplot -e "fronta='front_a.dat'; frontb='front_b.dat'; namea='A'; nameb='B'; out='FILE'; fmt='svg'; \
#               cols='2 3 4 6'; names='P_targ P_coll E_energy E_duration'" compare_fronts.gp
# The data files have the first six columns of front.dat: vertex P_targ P_coll E_energy E_energy_loc E_duration.
if (fmt eq 'png') { set terminal pngcairo size 1200,800 font ',10' } else { set terminal svg size 1200,800 font 'sans,10' }
set output out
n = words(cols)
c(k) = int(word(cols, k))
name(k) = word(names, k)
# A tic step of about a fifth of each objective's extent over both fronts (gnuplot's own step
# crowds a narrow panel).
array extent_lo[n]
array extent_hi[n]
do for [k = 1:n] {
  stats fronta using c(k) nooutput
  extent_lo[k] = STATS_min
  extent_hi[k] = STATS_max
  stats frontb using c(k) nooutput
  extent_lo[k] = STATS_min < extent_lo[k] ? STATS_min : extent_lo[k]
  extent_hi[k] = STATS_max > extent_hi[k] ? STATS_max : extent_hi[k]
}
nice(r) = (e = 10.0 ** floor(log10(r)), f = r / e, (f < 1.5 ? 1 : (f < 3 ? 2 : (f < 7 ? 5 : 10))) * e)
step(k) = extent_hi[k] > extent_lo[k] ? nice((extent_hi[k] - extent_lo[k]) / 5.0) : 0
pairs = n * (n - 1) / 2
rows = pairs > 3 ? 2 : 1
columns = pairs > 3 ? 3 : pairs
set multiplot layout rows, columns title 'Pareto vertices: '.namea.' (circles) vs '.nameb.' (triangles)' noenhanced
set key off
do for [a = 1:n-1] {
  do for [b = a+1:n] {
    set xlabel name(b) noenhanced
    if (step(b) > 0) { set xtics step(b) rotate by 30 right } else { set xtics autofreq rotate by 30 right }
    if (step(a) > 0) { set ytics step(a) } else { set ytics autofreq }
    set ylabel name(a) noenhanced
    plot fronta using c(b):c(a) with points pt 6 ps 0.9 lc rgb '#1f77b4', \
         frontb using c(b):c(a) with points pt 8 ps 0.9 lc rgb '#d62728'
  }
}
unset multiplot
unset output
