# Workspace figure: obstacles (black), target (green), waypoints (blue) and the sample
# closed-loop runs of one schedule coloured by localization status (grey off, orange booting,
# red on; with several modules a pair of colours per module), a cross where a run collided. Called by `tradeoff run`, in OUT/figures, as
#   gnuplot -e "runs='../trajectories/S.dat'; collisions='collisions_S.dat'; ncoll=3; \
#               colltitle='collision (3 of 100 runs)'; out='FILE.svg'; fmt='svg'; title='...'; \
#               xmin=0; xmax=10; ymin=0; ymax=10" workspace.gp
# The working directory holds obstacles.dat, target.dat, waypoints.dat (x y per line, blocks
# separated by blank lines); the collisions file has x y run, one row per colliding run.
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
# With several modules (modules=K, modnames='a b'): module m booting is status 1 + 2m, on 2 + 2m,
# each module its own pair of colours (the first module keeps orange and red).
if (!exists("modules")) modules = 1
if (!exists("modnames")) modnames = ''
oncol(m) = m == 0 ? 0xd62728 : (m == 1 ? 0x9467bd : (m == 2 ? 0x8c564b : (m == 3 ? 0x17becf : 0x000080)))
bootcol(m) = m == 0 ? 0xff8c00 : (m == 1 ? 0xe377c2 : (m == 2 ? 0xbcbd22 : (m == 3 ? 0x98df8a : 0x8080ff)))
colour(s) = s == 0 ? 0x808080 : ((int(s) - 1) % 2 == 0 ? bootcol((int(s) - 1) / 2) : oncol((int(s) - 1) / 2))
# A run that left the workspace collided outside it: its cross is drawn on the border.
clamp(v, lo, hi) = v < lo ? lo : (v > hi ? hi : v)
# Without a collision the file has no rows, and gnuplot would warn about it: it is left out.
crosses = ncoll > 0 ? "collisions using (clamp($1, xmin, xmax)):(clamp($2, ymin, ymax)) with points pt 2 ps 2.1 lw 4 lc rgb 'white' notitle, collisions using (clamp($1, xmin, xmax)):(clamp($2, ymin, ymax)) with points pt 2 ps 1.8 lw 2 lc rgb '#c00000' notitle," : ""
# The key's entries for the statuses: one pair per module when there are several.
statuskeys = modules > 1 ? "for [m=1:modules] NaN with lines lw 2 lc rgb bootcol(m - 1) title word(modnames, m).' booting' noenhanced, for [m=1:modules] NaN with lines lw 2 lc rgb oncol(m - 1) title word(modnames, m).' on' noenhanced," : "NaN with lines lw 2 lc rgb '#ff8c00' title 'booting', NaN with lines lw 2 lc rgb '#d62728' title 'on',"
plot 'obstacles.dat' using 1:2 with filledcurves closed fc rgb 'black' notitle, \
     'target.dat' using 1:2 with filledcurves closed fc rgb '#2ca02c' fs solid 0.6 title 'target', \
     runs using 2:3:(colour($4)) with lines lw 0.6 lc rgb variable notitle, \
     NaN with lines lw 2 lc rgb '#808080' title 'localization off', \
     @statuskeys \
     'waypoints.dat' using 1:2 with points pt 7 ps 0.8 lc rgb '#1f77b4' title 'waypoints', \
     @crosses \
     keyentry with points pt 2 ps 1.8 lw 2 lc rgb '#c00000' title colltitle noenhanced
