# SPDX-License-Identifier: GPL-3.0-or-later
# The figures of the tutorial pages, from the CSV files the tutorials write (run in the folder that holds them).
set datafile separator ','
set terminal pngcairo size 720,400 font ',10'
set grid
set xlabel 't (s)'
set logscale y
set format y '10^{%L}'

set output 'tutorial-01.png'
set ylabel '|e|'
plot 'tutorial-01.csv' using 1:2 every ::1 with lines lw 2 title 'SO-PBVS, L_s^1'

set output 'tutorial-02.png'
set ylabel '|e| (normalized image coordinates)'
plot 'tutorial-02-G1.csv' using 1:2 every ::1 with lines lw 2 title 'G1 (current)', \
     'tutorial-02-G2.csv' using 1:2 every ::1 with lines lw 2 title 'G2 (desired)', \
     'tutorial-02-G3.csv' using 1:2 every ::1 with lines lw 2 title 'G3 (mean)'

set output 'tutorial-03.png'
set ylabel '|e|'
set y2label '|tau| (N m)'
set y2tics
plot 'tutorial-03.csv' using 1:2 every ::1 with lines lw 2 title '|e|', \
     'tutorial-03.csv' using 1:3 every ::1 axes x1y2 with lines lw 1 title '|tau|'
unset y2tics
unset y2label

set output 'tutorial-04.png'
set ylabel '|e|'
plot 'tutorial-04.csv' using 1:2 every ::1 with lines lw 2 title 'SO-PBVS from the detected tag'
