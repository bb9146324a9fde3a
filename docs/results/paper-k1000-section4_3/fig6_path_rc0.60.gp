set terminal pngcairo size 720,480 noenhanced
set output 'fig6_path_rc0.60.png'
set datafile separator ','
set key outside top center horizontal
set title "Figure 6: path length, rc = 0.60\nmean over 10 worlds, bars: ± 1 sd across worlds, cut at 10"
set xlabel 'obstacles (of 256 cells)'
set ylabel 'path length per test trial (steps), log scale'
set xrange [0:70]
set logscale y
set format y '%g'
set yrange [10:*]
names = 'satisficing softmax'
plot for [i=1:2] 'section4_3_density.csv' using (strcol(1) eq '0.60' && strcol(3) eq word(names, i) ? $2 + 1.2 * i - 1.8 : 1/0):4:($4 - $5 > 10 ? $4 - $5 : 10):($4 + $5) with yerrorlines lc i title word(names, i)
