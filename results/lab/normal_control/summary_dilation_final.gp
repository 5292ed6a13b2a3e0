set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'summary_dilation_final.png'
set datafile missing 'NaN'
set title 'z* at the end of shear'
set xlabel 'normal_control'
set ylabel 'dilation_final'
set grid
set key outside right top box
plot 'summary_dilation_final.dat' index 0 using 1:2:3 with yerrorbars pt 7 ps 1 lt 1 notitle, \
     'summary_dilation_final.dat' index 1 using 1:2:3 with yerrorbars pt 7 ps 1 lt 2 title 'normal_stiffness=125000.0'
