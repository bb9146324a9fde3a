set terminal pngcairo size 720,480 noenhanced
set output 'fig7_collisions_rc0.99.png'
set datafile separator ','
set key outside top center horizontal
set title "Figure 7: collisions, rc = 0.99\nmean over 10 worlds, bars: ± 1 sd across worlds"
set xlabel 'obstacles (of 256 cells)'
set ylabel 'collisions per test trial'
set xrange [0:70]
set yrange [0:*]
names = 'satisficing softmax'
plot for [i=1:2] 'section4_3_density.csv' using (strcol(1) eq '0.99' && strcol(3) eq word(names, i) ? $2 + 1.2 * i - 1.8 : 1/0):6:($6 - $7 > 0 ? $6 - $7 : 0):($6 + $7) with yerrorlines lc i title word(names, i)
