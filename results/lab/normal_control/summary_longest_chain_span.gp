set terminal pngcairo noenhanced size 800,560 font 'sans,11'
set output 'summary_longest_chain_span.png'
set datafile missing 'NaN'
set title 'force chains at the end of shear: longest chain''s span / D'
set xlabel 'normal_control'
set ylabel 'longest_chain_span'
set grid
set key outside right top box
plot 'summary_longest_chain_span.dat' index 0 using 1:2:3 with yerrorbars pt 7 ps 1 lt 1 notitle, \
     'summary_longest_chain_span.dat' index 1 using 1:2:3 with yerrorbars pt 7 ps 1 lt 2 title 'normal_stiffness=125000.0'
