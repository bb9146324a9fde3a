set terminal pngcairo size 720,480 noenhanced
set output 'fig8_convergence_rc0.99.png'
set datafile separator ','
set key outside top center horizontal
set title "Figure 8: convergence epoch, rc = 0.99 (worlds that converged)\nmean over 10 worlds, bars: ± 1 sd across worlds"
set xlabel 'obstacles (of 256 cells)'
set ylabel 'convergence epoch (learning epochs)'
set xrange [0:70]
set yrange [0:*]
names = 'satisficing softmax'
plot for [i=1:2] 'section4_3_density.csv' using (strcol(1) eq '0.99' && $10 > 0 && strcol(3) eq word(names, i) ? $2 + 1.2 * i - 1.8 : 1/0):8:($8 - $9 > 0 ? $8 - $9 : 0):($8 + $9) with yerrorlines lc i title word(names, i)
