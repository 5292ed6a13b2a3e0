set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'members_mu_b_packing_fraction.png'
set datafile missing 'NaN'
set title 'bulk friction against packing density, one mark per member'
set xlabel 'packing fraction after loading'
set ylabel 'mu_b'
set grid
set key outside right top box
plot 'members_mu_b_packing_fraction.dat' index 0 using 1:2 with points pt 7 ps 1 lt 1 title 'normal_control=constant_load window', \
     'members_mu_b_packing_fraction.dat' index 1 using 1:2 with points pt 7 ps 1 lt 2 title 'normal_control=constant_load peak', \
     'members_mu_b_packing_fraction.dat' index 2 using 1:2 with points pt 7 ps 1 lt 3 title 'normal_control=constant_volume window', \
     'members_mu_b_packing_fraction.dat' index 3 using 1:2 with points pt 7 ps 1 lt 4 title 'normal_control=constant_volume peak', \
     'members_mu_b_packing_fraction.dat' index 4 using 1:2 with points pt 7 ps 1 lt 5 title 'normal_control=constant_stiffness normal_stiffness=125000.0 window', \
     'members_mu_b_packing_fraction.dat' index 5 using 1:2 with points pt 7 ps 1 lt 6 title 'normal_control=constant_stiffness normal_stiffness=125000.0 peak'
