set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'mu_b.png'
set datafile missing 'NaN'
set title 'mu_b = F_S / F_N against x* (shear stage)'
set xlabel 'x* = shear displacement / D'
set ylabel 'mu_b'
set grid
set key outside right top box
plot 'mu_b.dat' index 0 using 1:2 with lines lw 2 lt 1 title 'dem', \
     'mu_b.dat' index 1 using 1:2 with lines lw 2 lt 2 title 'bullet', \
     'mu_b.dat' index 2 using 1:2 with lines lw 2 lt 3 title 'liggghts'
