set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'members_mu_b_packing_fraction.png'
set datafile missing 'NaN'
set title 'bulk friction against packing density, one mark per member'
set xlabel 'packing fraction after loading'
set ylabel 'mu_b'
set grid
set key outside right top box
plot 'members_mu_b_packing_fraction.dat' index 0 using 1:2 with points pt 7 ps 1 lt 1 title 'alpha=0.1 window', \
     'members_mu_b_packing_fraction.dat' index 1 using 1:2 with points pt 7 ps 1 lt 2 title 'alpha=0.1 peak', \
     'members_mu_b_packing_fraction.dat' index 2 using 1:2 with points pt 7 ps 1 lt 3 title 'alpha=1 window', \
     'members_mu_b_packing_fraction.dat' index 3 using 1:2 with points pt 7 ps 1 lt 4 title 'alpha=1 peak', \
     'members_mu_b_packing_fraction.dat' index 4 using 1:2 with points pt 7 ps 1 lt 5 title 'alpha=10 window', \
     'members_mu_b_packing_fraction.dat' index 5 using 1:2 with points pt 7 ps 1 lt 6 title 'alpha=10 peak', \
     'members_mu_b_packing_fraction.dat' index 6 using 1:2 with points pt 7 ps 1 lt 7 title 'alpha=100 window', \
     'members_mu_b_packing_fraction.dat' index 7 using 1:2 with points pt 7 ps 1 lt 8 title 'alpha=100 peak'
