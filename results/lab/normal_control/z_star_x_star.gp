set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'z_star_x_star.png'
set datafile missing 'NaN'
set title 'dilation, mean over packings'
set xlabel 'x* = x / D'
set ylabel 'z* = z / D'
set grid
set key outside right top box
plot 'z_star_x_star.dat' index 0 using 1:2 with lines lw 2 lt 1 title 'normal_control=constant_load (n=3)', \
     'z_star_x_star.dat' index 1 using 1:2 with lines lw 2 lt 2 title 'normal_control=constant_volume (n=3)', \
     'z_star_x_star.dat' index 2 using 1:2 with lines lw 2 lt 3 title 'normal_control=constant_stiffness normal_stiffness=125000.0 (n=3)'
