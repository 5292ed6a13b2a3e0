set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'summary_mu_b_mean.png'
set datafile missing 'NaN'
set title 'mu_b over the averaging window'
set xlabel 'normal_control'
set ylabel 'mu_b_mean'
set grid
set key outside right top box
plot 'summary_mu_b_mean.dat' index 0 using 1:2:3 with yerrorbars pt 7 ps 1 lt 1 notitle, \
     'summary_mu_b_mean.dat' index 1 using 1:2:3 with yerrorbars pt 7 ps 1 lt 2 title 'normal_stiffness=125000.0'
