# Pareto front in 3-D (the first three objectives; with four, the fourth is the colour) and,
# in a second figure, every 2-D projection. Called by `tradeoff run` as
#   gnuplot -e "front='front.dat'; refs='references.dat'; out='BASE'; fmt='svg'; \
#               cols='2 3 4'; names='P_targ P_coll E_energy'; title='...'" pareto_front.gp
# front.dat: vertex P_targ P_coll E_energy E_energy_loc E_duration (one vertex a line);
# references.dat: the same columns for sigma_on (row 1) and sigma_off (row 2).
# Writes BASE_3d.FMT and BASE_projections.FMT.
ext = fmt eq 'png' ? '.png' : '.svg'
if (fmt eq 'png') { set terminal pngcairo size 900,750 font ',10' } else { set terminal svg size 900,750 font 'sans,10' }
n = words(cols)
c(k) = int(word(cols, k))
name(k) = word(names, k)

if (n >= 3) {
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
}

# Every pair of objectives.
pairs = n * (n - 1) / 2
rows = pairs > 3 ? 2 : 1
columns = pairs > 3 ? 3 : pairs
set output out.'_projections'.ext
unset title
set key off
set multiplot layout rows, columns title title.' — projections of the Pareto vertices (red: sigma_on, blue: sigma_off)' noenhanced
do for [a = 1:n-1] {
  do for [b = a+1:n] {
    set xlabel name(b) noenhanced
    set xtics rotate by 30 right
    set ylabel name(a) noenhanced
    plot front using c(b):c(a) with points pt 7 ps 0.8 lc rgb '#333333', \
         refs every ::0::0 using c(b):c(a) with points pt 6 ps 2 lw 2 lc rgb '#d62728', \
         refs every ::1::1 using c(b):c(a) with points pt 4 ps 2 lw 2 lc rgb '#1f77b4'
  }
}
unset multiplot
unset output
