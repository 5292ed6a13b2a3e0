set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'members_mu_b_packing_fraction.png'
set datafile missing 'NaN'
set title 'bulk friction against packing density, one mark per member'
set xlabel 'packing fraction after loading'
set ylabel 'mu_b'
set grid
set key outside right top box
plot 'members_mu_b_packing_fraction.dat' index 0 using 1:2 with points pt 7 ps 1 lt 1 title 'friction=0.3 length=0.03 width=0.03 count=101 normal_load=45.0 plate_mass=0.009 window', \
     'members_mu_b_packing_fraction.dat' index 1 using 1:2 with points pt 7 ps 1 lt 2 title 'friction=0.3 length=0.03 width=0.03 count=101 normal_load=45.0 plate_mass=0.009 peak', \
     'members_mu_b_packing_fraction.dat' index 2 using 1:2 with points pt 7 ps 1 lt 3 title 'friction=0.3 length=0.05 width=0.05 count=281 normal_load=125.0 plate_mass=0.025 window', \
     'members_mu_b_packing_fraction.dat' index 3 using 1:2 with points pt 7 ps 1 lt 4 title 'friction=0.3 length=0.05 width=0.05 count=281 normal_load=125.0 plate_mass=0.025 peak', \
     'members_mu_b_packing_fraction.dat' index 4 using 1:2 with points pt 7 ps 1 lt 5 title 'friction=0.3 length=0.075 width=0.075 count=633 normal_load=281.25 plate_mass=0.05625 window', \
     'members_mu_b_packing_fraction.dat' index 5 using 1:2 with points pt 7 ps 1 lt 6 title 'friction=0.3 length=0.075 width=0.075 count=633 normal_load=281.25 plate_mass=0.05625 peak', \
     'members_mu_b_packing_fraction.dat' index 6 using 1:2 with points pt 7 ps 1 lt 7 title 'friction=0.3 length=0.1 width=0.1 count=1125 normal_load=500.0 plate_mass=0.1 window', \
     'members_mu_b_packing_fraction.dat' index 7 using 1:2 with points pt 7 ps 1 lt 8 title 'friction=0.3 length=0.1 width=0.1 count=1125 normal_load=500.0 plate_mass=0.1 peak', \
     'members_mu_b_packing_fraction.dat' index 8 using 1:2 with points pt 7 ps 1 lt 9 title 'friction=0.6 length=0.03 width=0.03 count=101 normal_load=45.0 plate_mass=0.009 window', \
     'members_mu_b_packing_fraction.dat' index 9 using 1:2 with points pt 7 ps 1 lt 10 title 'friction=0.6 length=0.03 width=0.03 count=101 normal_load=45.0 plate_mass=0.009 peak', \
     'members_mu_b_packing_fraction.dat' index 10 using 1:2 with points pt 7 ps 1 lt 11 title 'friction=0.6 length=0.05 width=0.05 count=281 normal_load=125.0 plate_mass=0.025 window', \
     'members_mu_b_packing_fraction.dat' index 11 using 1:2 with points pt 7 ps 1 lt 12 title 'friction=0.6 length=0.05 width=0.05 count=281 normal_load=125.0 plate_mass=0.025 peak', \
     'members_mu_b_packing_fraction.dat' index 12 using 1:2 with points pt 7 ps 1 lt 13 title 'friction=0.6 length=0.075 width=0.075 count=633 normal_load=281.25 plate_mass=0.05625 window', \
     'members_mu_b_packing_fraction.dat' index 13 using 1:2 with points pt 7 ps 1 lt 14 title 'friction=0.6 length=0.075 width=0.075 count=633 normal_load=281.25 plate_mass=0.05625 peak', \
     'members_mu_b_packing_fraction.dat' index 14 using 1:2 with points pt 7 ps 1 lt 15 title 'friction=0.6 length=0.1 width=0.1 count=1125 normal_load=500.0 plate_mass=0.1 window', \
     'members_mu_b_packing_fraction.dat' index 15 using 1:2 with points pt 7 ps 1 lt 16 title 'friction=0.6 length=0.1 width=0.1 count=1125 normal_load=500.0 plate_mass=0.1 peak', \
     'members_mu_b_packing_fraction.dat' index 16 using 1:2 with points pt 7 ps 1 lt 17 title 'friction=0.9 length=0.03 width=0.03 count=101 normal_load=45.0 plate_mass=0.009 window', \
     'members_mu_b_packing_fraction.dat' index 17 using 1:2 with points pt 7 ps 1 lt 18 title 'friction=0.9 length=0.03 width=0.03 count=101 normal_load=45.0 plate_mass=0.009 peak', \
     'members_mu_b_packing_fraction.dat' index 18 using 1:2 with points pt 7 ps 1 lt 19 title 'friction=0.9 length=0.05 width=0.05 count=281 normal_load=125.0 plate_mass=0.025 window', \
     'members_mu_b_packing_fraction.dat' index 19 using 1:2 with points pt 7 ps 1 lt 20 title 'friction=0.9 length=0.05 width=0.05 count=281 normal_load=125.0 plate_mass=0.025 peak', \
     'members_mu_b_packing_fraction.dat' index 20 using 1:2 with points pt 7 ps 1 lt 21 title 'friction=0.9 length=0.075 width=0.075 count=633 normal_load=281.25 plate_mass=0.05625 window', \
     'members_mu_b_packing_fraction.dat' index 21 using 1:2 with points pt 7 ps 1 lt 22 title 'friction=0.9 length=0.075 width=0.075 count=633 normal_load=281.25 plate_mass=0.05625 peak', \
     'members_mu_b_packing_fraction.dat' index 22 using 1:2 with points pt 7 ps 1 lt 23 title 'friction=0.9 length=0.1 width=0.1 count=1125 normal_load=500.0 plate_mass=0.1 window', \
     'members_mu_b_packing_fraction.dat' index 23 using 1:2 with points pt 7 ps 1 lt 24 title 'friction=0.9 length=0.1 width=0.1 count=1125 normal_load=500.0 plate_mass=0.1 peak', \
     'members_mu_b_packing_fraction.dat' index 24 using 1:2 with points pt 7 ps 1 lt 25 title 'friction=0.3 length=0.146 width=0.146 count=2398 normal_load=1065.8 plate_mass=0.21316 window', \
     'members_mu_b_packing_fraction.dat' index 25 using 1:2 with points pt 7 ps 1 lt 26 title 'friction=0.3 length=0.146 width=0.146 count=2398 normal_load=1065.8 plate_mass=0.21316 peak', \
     'members_mu_b_packing_fraction.dat' index 26 using 1:2 with points pt 7 ps 1 lt 27 title 'friction=0.6 length=0.146 width=0.146 count=2398 normal_load=1065.8 plate_mass=0.21316 window', \
     'members_mu_b_packing_fraction.dat' index 27 using 1:2 with points pt 7 ps 1 lt 28 title 'friction=0.6 length=0.146 width=0.146 count=2398 normal_load=1065.8 plate_mass=0.21316 peak', \
     'members_mu_b_packing_fraction.dat' index 28 using 1:2 with points pt 7 ps 1 lt 29 title 'friction=0.9 length=0.146 width=0.146 count=2398 normal_load=1065.8 plate_mass=0.21316 window', \
     'members_mu_b_packing_fraction.dat' index 29 using 1:2 with points pt 7 ps 1 lt 30 title 'friction=0.9 length=0.146 width=0.146 count=2398 normal_load=1065.8 plate_mass=0.21316 peak'
