set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'pareto_mu_b_mean.png'
set datafile missing 'NaN'
set title 'error of mu_b_mean against wall time'
set xlabel 'wall time per run (s)'
set ylabel '|mu_b_mean - reference|'
set grid
set key outside right top box
set logscale x
plot 'pareto_mu_b_mean.dat' index 0 using 1:2:3 with yerrorbars pt 7 ps 1 lt 1 title 'dem', \
     'pareto_mu_b_mean.dat' index 1 using 1:2:3 with yerrorbars pt 7 ps 1 lt 2 title 'bullet', \
     'pareto_mu_b_mean.dat' index 2 using 1:2 with lines lw 2 lt 3 title 'noise floor'
