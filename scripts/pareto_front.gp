# Pareto front in 3-D (the first three objectives; with four, the fourth is the colour) and,
# in a second figure, every 2-D projection with each vertex's 95% intervals. Called by
# `tradeoff run`, in OUT/figures, as
#   gnuplot -e "front='front.dat'; refs='front_references.dat'; out='BASE'; fmt='svg'; \
#               cols='2 3 4'; names='P_targ P_coll E_energy'; title='...'" pareto_front.gp
# front.dat: vertex P_targ P_coll E_energy E_energy_loc E_duration, then the 95% interval (low,
# high) of each of the five in that order: the objective in column c has its interval in
# columns 2c+3 and 2c+4 (NaN when unknown). references.dat: the same columns for sigma_on (row 1)
# and sigma_off (row 2). Writes BASE_3d.FMT (three objectives or more) and BASE_projections.FMT.
ext = fmt eq 'png' ? '.png' : '.svg'
n = words(cols)
c(k) = int(word(cols, k))
lo(k) = 2 * c(k) + 3
hi(k) = 2 * c(k) + 4
name(k) = word(names, k)

if (n >= 3) {
if (fmt eq 'png') { set terminal pngcairo size 900,750 font ',10' } else { set terminal svg size 900,750 font 'sans,10' }
set output out.'_3d'.ext
set title title.' — Pareto vertices' noenhanced
set xlabel name(1) noenhanced
set ylabel name(2) noenhanced
set zlabel name(3) rotate parallel noenhanced
set ticslevel 0
set view 60, 35
set key top left
set grid x y z
# Drop lines from the floor (the least value of the third objective) to every vertex.
stats front using c(3) nooutput
zlo = STATS_min
set zrange [zlo:*]
if (n >= 4) {
  set cblabel name(4) noenhanced
  splot front using c(1):c(2):(zlo):(0):(0):(column(c(3)) - zlo) with vectors nohead lc rgb '#aaaaaa' notitle, \
        front using c(1):c(2):c(3):c(4) with points pt 7 ps 1.0 lc palette title 'vertices', \
        refs every ::0::0 using c(1):c(2):c(3) with points pt 6 ps 2.2 lw 2 lc rgb '#d62728' title 'sigma_on' noenhanced, \
        refs every ::1::1 using c(1):c(2):c(3) with points pt 4 ps 2.2 lw 2 lc rgb '#1f77b4' title 'sigma_off' noenhanced
} else {
  splot front using c(1):c(2):(zlo):(0):(0):(column(c(3)) - zlo) with vectors nohead lc rgb '#aaaaaa' notitle, \
        front using c(1):c(2):c(3) with points pt 7 ps 1.0 lc rgb '#333333' title 'vertices', \
        refs every ::0::0 using c(1):c(2):c(3) with points pt 6 ps 2.2 lw 2 lc rgb '#d62728' title 'sigma_on' noenhanced, \
        refs every ::1::1 using c(1):c(2):c(3) with points pt 4 ps 2.2 lw 2 lc rgb '#1f77b4' title 'sigma_off' noenhanced
}
unset output
reset
}

# Every pair of objectives: one row of up to three panels, two rows for six.
pairs = n * (n - 1) / 2
rows = pairs > 3 ? 2 : 1
columns = pairs > 3 ? 3 : pairs
width = columns == 1 ? 700 : 1200
height = rows == 1 ? 560 : 960
if (fmt eq 'png') { set terminal pngcairo size width,height font ',10' } else { set terminal svg size width,height font 'sans,10' }

# Each objective's extent over the vertices, the references and their intervals, for a tic step
# that gives about five intervals per axis (gnuplot's own step crowds a narrow panel). An unknown
# interval (NaN) counts as the value itself, and draws no bar.
low(k) = valid(lo(k)) ? column(lo(k)) : column(c(k))
high(k) = valid(hi(k)) ? column(hi(k)) : column(c(k))
array extent_lo[n]
array extent_hi[n]
# (One column at a time: stats on two would fit a line and warn about it.)
do for [k = 1:n] {
  stats front using (low(k)) nooutput
  extent_lo[k] = STATS_min
  stats front using (high(k)) nooutput
  extent_hi[k] = STATS_max
  undefine STATS_*
  stats refs using (low(k)) nooutput
  if (exists('STATS_min')) { extent_lo[k] = STATS_min < extent_lo[k] ? STATS_min : extent_lo[k] }
  undefine STATS_*
  stats refs using (high(k)) nooutput
  if (exists('STATS_max')) { extent_hi[k] = STATS_max > extent_hi[k] ? STATS_max : extent_hi[k] }
}
nice(r) = (e = 10.0 ** floor(log10(r)), f = r / e, (f < 1.5 ? 1 : (f < 3 ? 2 : (f < 7 ? 5 : 10))) * e)
step(k) = extent_hi[k] > extent_lo[k] ? nice((extent_hi[k] - extent_lo[k]) / 5.0) : 0

set output out.'_projections'.ext
set key off
set grid
set bars small
set multiplot layout rows, columns title title.' — projections of the Pareto vertices'."\n".'red circle: sigma_on, blue square: sigma_off; bars: 95% intervals (prediction +- 1.96 SE)' noenhanced
do for [a = 1:n-1] {
  do for [b = a+1:n] {
    set xlabel name(b) noenhanced
    set ylabel name(a) noenhanced
    if (step(b) > 0) { set xtics step(b) rotate by 30 right } else { set xtics autofreq rotate by 30 right }
    if (step(a) > 0) { set ytics step(a) } else { set ytics autofreq }
    plot front using c(b):c(a):(low(b)):(high(b)):(low(a)):(high(a)) with xyerrorbars pt 0 lw 1 lc rgb '#999999', \
         front using c(b):c(a) with points pt 7 ps 0.8 lc rgb '#333333', \
         refs every ::0::0 using c(b):c(a):(low(b)):(high(b)):(low(a)):(high(a)) with xyerrorbars pt 0 lw 1 lc rgb '#d62728', \
         refs every ::0::0 using c(b):c(a) with points pt 6 ps 2 lw 2 lc rgb '#d62728', \
         refs every ::1::1 using c(b):c(a):(low(b)):(high(b)):(low(a)):(high(a)) with xyerrorbars pt 0 lw 1 lc rgb '#1f77b4', \
         refs every ::1::1 using c(b):c(a) with points pt 4 ps 2 lw 2 lc rgb '#1f77b4'
  }
}
unset multiplot
unset output
