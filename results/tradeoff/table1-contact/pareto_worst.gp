set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'pareto_worst.png'
set datafile missing 'NaN'
set title 'worst error / tolerance against wall time (1 = at tolerance)'
set xlabel 'wall time per run (s)'
set ylabel 'max over mu_b_mean, mu_b_peak, dilation_final of error / tolerance'
set grid
set key outside right top box
set logscale x
plot 'pareto_worst.dat' index 0 using 1:2 with points pt 7 ps 1 lt 1 title 'dem', \
     'pareto_worst.dat' index 1 using 1:2 with points pt 7 ps 1 lt 2 title 'bullet'
