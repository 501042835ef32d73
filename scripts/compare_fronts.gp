# Two designs' Pareto fronts in one figure: every 2-D projection, design A as circles, design B
# as triangles. Called by `tradeoff compare` as
#   gnuplot -e "fronta='a.dat'; frontb='b.dat'; namea='A'; nameb='B'; out='FILE'; fmt='svg'; \
#               cols='2 3 4 6'; names='P_targ P_coll E_energy E_duration'" compare_fronts.gp
# The data files have the columns of front.dat: vertex P_targ P_coll E_energy E_energy_loc E_duration.
if (fmt eq 'png') { set terminal pngcairo size 1200,800 font ',10' } else { set terminal svg size 1200,800 font 'sans,10' }
set output out
n = words(cols)
c(k) = int(word(cols, k))
name(k) = word(names, k)
pairs = n * (n - 1) / 2
rows = pairs > 3 ? 2 : 1
columns = pairs > 3 ? 3 : pairs
set multiplot layout rows, columns title 'Pareto vertices: '.namea.' (circles) vs '.nameb.' (triangles)' noenhanced
set key off
do for [a = 1:n-1] {
  do for [b = a+1:n] {
    set xlabel name(b) noenhanced
    set xtics rotate by 30 right
    set ylabel name(a) noenhanced
    plot fronta using c(b):c(a) with points pt 6 ps 0.9 lc rgb '#1f77b4', \
         frontb using c(b):c(a) with points pt 8 ps 0.9 lc rgb '#d62728'
  }
}
unset multiplot
unset output
