# Workspace figure: obstacles (black), target (green), waypoints (blue) and the sample
# closed-loop runs of one schedule coloured by localization status (grey off, orange booting,
# red on). Called by `tradeoff run` as
#   gnuplot -e "datadir='DIR'; runs='FILE'; out='FILE.svg'; fmt='svg'; title='...'; \
#               xmin=0; xmax=10; ymin=0; ymax=10" workspace.gp
# DIR holds obstacles.dat, target.dat, waypoints.dat (x y per line, blocks separated by blank lines).
# Canvas shaped like the workspace, plus room for the title and the key.
height = int(900.0 * (ymax - ymin) / (xmax - xmin)) + 160
if (fmt eq 'png') { set terminal pngcairo size 900,height font ',11' } else { set terminal svg size 900,height font 'sans,11' }
set output out
set title title noenhanced
set size ratio -1
set xrange [xmin:xmax]
set yrange [ymin:ymax]
set xlabel 'x_1 [m]'
set ylabel 'x_2 [m]'
set key outside bottom center horizontal
colour(s) = s == 0 ? 0x808080 : (s == 1 ? 0xff8c00 : 0xd62728)
plot datadir.'/obstacles.dat' using 1:2 with filledcurves closed fc rgb 'black' notitle, \
     datadir.'/target.dat' using 1:2 with filledcurves closed fc rgb '#2ca02c' fs solid 0.6 title 'target', \
     runs using 2:3:(colour($4)) with lines lw 0.6 lc rgb variable notitle, \
     NaN with lines lw 2 lc rgb '#808080' title 'localization off', \
     NaN with lines lw 2 lc rgb '#ff8c00' title 'booting', \
     NaN with lines lw 2 lc rgb '#d62728' title 'on', \
     datadir.'/waypoints.dat' using 1:2 with points pt 7 ps 0.8 lc rgb '#1f77b4' title 'waypoints'
