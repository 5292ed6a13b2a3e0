set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'mohr_coulomb.png'
set datafile missing 'NaN'
set title 'Mohr-Coulomb envelope'
set xlabel 'sigma (kPa)'
set ylabel 'tau (kPa)'
set grid
set key outside right top box
plot 'mohr_coulomb.dat' index 0 using 1:2 with points pt 7 ps 1 lt 1 title 'window', \
     'mohr_coulomb.dat' index 1 using 1:2 with lines lw 2 lt 2 title 'window: c = 12.4 kPa, phi = 16.2 deg', \
     'mohr_coulomb.dat' index 2 using 1:2 with points pt 7 ps 1 lt 3 title 'peak', \
     'mohr_coulomb.dat' index 3 using 1:2 with lines lw 2 lt 4 title 'peak: c = 27.2 kPa, phi = 37.2 deg', \
     'mohr_coulomb.dat' index 4 using 1:2 with points pt 7 ps 1 lt 5 title 'residual', \
     'mohr_coulomb.dat' index 5 using 1:2 with lines lw 2 lt 6 title 'residual: c = 26.3 kPa, phi = 34.5 deg'
