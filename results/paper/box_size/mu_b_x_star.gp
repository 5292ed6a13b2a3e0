set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'mu_b_x_star.png'
set datafile missing 'NaN'
set title 'bulk friction, mean over packings'
set xlabel 'x* = x / D'
set ylabel 'mu_b = F_S / F_N'
set grid
set key outside right top box
plot 'mu_b_x_star.dat' index 0 using 1:2 with lines lw 2 lt 1 title 'friction=0.3 length=0.03 width=0.03 count=101 normal_load=45.0 plate_mass=0.009 (n=3)', \
     'mu_b_x_star.dat' index 1 using 1:2 with lines lw 2 lt 2 title 'friction=0.3 length=0.05 width=0.05 count=281 normal_load=125.0 plate_mass=0.025 (n=3)', \
     'mu_b_x_star.dat' index 2 using 1:2 with lines lw 2 lt 3 title 'friction=0.3 length=0.075 width=0.075 count=633 normal_load=281.25 plate_mass=0.05625 (n=3)', \
     'mu_b_x_star.dat' index 3 using 1:2 with lines lw 2 lt 4 title 'friction=0.3 length=0.1 width=0.1 count=1125 normal_load=500.0 plate_mass=0.1 (n=3)', \
     'mu_b_x_star.dat' index 4 using 1:2 with lines lw 2 lt 5 title 'friction=0.6 length=0.03 width=0.03 count=101 normal_load=45.0 plate_mass=0.009 (n=3)', \
     'mu_b_x_star.dat' index 5 using 1:2 with lines lw 2 lt 6 title 'friction=0.6 length=0.05 width=0.05 count=281 normal_load=125.0 plate_mass=0.025 (n=3)', \
     'mu_b_x_star.dat' index 6 using 1:2 with lines lw 2 lt 7 title 'friction=0.6 length=0.075 width=0.075 count=633 normal_load=281.25 plate_mass=0.05625 (n=3)', \
     'mu_b_x_star.dat' index 7 using 1:2 with lines lw 2 lt 8 title 'friction=0.6 length=0.1 width=0.1 count=1125 normal_load=500.0 plate_mass=0.1 (n=3)', \
     'mu_b_x_star.dat' index 8 using 1:2 with lines lw 2 lt 9 title 'friction=0.9 length=0.03 width=0.03 count=101 normal_load=45.0 plate_mass=0.009 (n=3)', \
     'mu_b_x_star.dat' index 9 using 1:2 with lines lw 2 lt 10 title 'friction=0.9 length=0.05 width=0.05 count=281 normal_load=125.0 plate_mass=0.025 (n=3)', \
     'mu_b_x_star.dat' index 10 using 1:2 with lines lw 2 lt 11 title 'friction=0.9 length=0.075 width=0.075 count=633 normal_load=281.25 plate_mass=0.05625 (n=3)', \
     'mu_b_x_star.dat' index 11 using 1:2 with lines lw 2 lt 12 title 'friction=0.9 length=0.1 width=0.1 count=1125 normal_load=500.0 plate_mass=0.1 (n=3)', \
     'mu_b_x_star.dat' index 12 using 1:2 with lines lw 2 lt 13 title 'friction=0.3 length=0.146 width=0.146 count=2398 normal_load=1065.8 plate_mass=0.21316 (n=3)', \
     'mu_b_x_star.dat' index 13 using 1:2 with lines lw 2 lt 14 title 'friction=0.6 length=0.146 width=0.146 count=2398 normal_load=1065.8 plate_mass=0.21316 (n=3)', \
     'mu_b_x_star.dat' index 14 using 1:2 with lines lw 2 lt 15 title 'friction=0.9 length=0.146 width=0.146 count=2398 normal_load=1065.8 plate_mass=0.21316 (n=3)'
