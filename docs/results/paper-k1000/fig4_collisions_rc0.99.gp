set terminal pngcairo size 720,480 noenhanced
set output 'fig4_collisions_rc0.99.png'
set datafile separator ','
set key outside top center horizontal
set title "Figure 4: collisions per test trial, corridor world, rc = 0.99\nmean over 1000 learners, band: 95 % t-interval; below 0.001 drawn at 0.001"
set xlabel 'learning epochs completed'
set ylabel 'collisions per test trial (log scale)'
set logscale y
set yrange [0.001:*]
set format y '%g'
set style fill transparent solid 0.2 noborder
names = 'satisficing softmax greedy'
at(i) = strcol(1) eq '0.99' && strcol(2) eq word(names, i)
plot for [i=1:3] 'section4_2_curves.csv' using (at(i) ? $3 : 1/0):($5 - $6 > 0.001 ? $5 - $6 : 0.001):($5 + $6 > 0.001 ? $5 + $6 : 0.001) with filledcurves lc i notitle, \
     for [i=1:3] 'section4_2_curves.csv' using (at(i) ? $3 : 1/0):($5 > 0.001 ? $5 : 0.001) with lines lc i lw 2 title word(names, i)
