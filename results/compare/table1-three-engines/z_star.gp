set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'z_star.png'
set datafile missing 'NaN'
set title 'z* (dilation) against x* (shear stage)'
set xlabel 'x* = shear displacement / D'
set ylabel 'z* = plate rise / D'
set grid
set key outside right top box
plot 'z_star.dat' index 0 using 1:2 with lines lw 2 lt 1 title 'dem', \
     'z_star.dat' index 1 using 1:2 with lines lw 2 lt 2 title 'bullet', \
     'z_star.dat' index 2 using 1:2 with lines lw 2 lt 3 title 'liggghts'
