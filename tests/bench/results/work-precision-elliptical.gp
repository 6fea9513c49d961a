$f0 << EOD
6 0.7118 24.65 4.797
8 0.9171 6.23 4.131
12 1.637 1.216 1.999
16 2.236 0.3766 0.9535
24 3.357 0.06099 0.3358
32 4.504 0.01311 0.1081
48 6.803 0.001161 0.01076
64 9.067 0.0002402 0.001869
96 14.18 3.55e-05 0.0002243
128 19.12 1.022e-05 5.929e-05
EOD
$f1 << EOD
6 0.7958 64.22 2.906
8 1.044 6.704 3.889
12 1.981 1.303 2.123
16 2.715 0.3776 1.024
24 4.218 0.04709 0.3047
32 5.72 0.006993 0.07853
48 8.766 0.00022 0.003791
64 11.81 1.548e-05 0.0002559
96 18.37 6.317e-07 7.419e-06
128 24.39 9.593e-08 6.865e-07
EOD
$f2 << EOD
6 0.7606 149.3 4.018
8 1.162 15.39 4.122
12 2.237 1.261 2.054
16 3.243 0.4115 1.094
24 5.287 0.04688 0.3059
32 7.359 0.005748 0.07019
48 11.42 9.884e-05 0.00223
64 15.41 2.841e-06 7.497e-05
96 23.57 3.081e-08 4.109e-07
128 31.88 6.382e-09 5.454e-07
EOD
$f3 << EOD
8 1.16 30.46 3.338
12 2.44 1.307 2.077
16 3.694 0.4233 1.107
24 6.191 0.05066 0.3206
32 8.706 0.005684 0.06992
48 13.98 6.857e-05 0.001729
64 19.06 1.071e-06 3.655e-05
96 29.37 5.318e-09 3.023e-07
128 40.29 3.156e-09 3.793e-07
EOD
$f4 << EOD
6 0.7799 97.06 2.166
8 1.006 3.148 3.042
12 1.649 0.09876 0.4267
16 2.209 0.009831 0.05219
24 3.308 0.0008764 0.001398
32 4.42 0.0002179 0.0001624
48 6.647 3.555e-05 2.78e-05
64 8.88 1.035e-05 8.401e-06
96 13.77 1.895e-06 1.637e-06
128 18.6 5.786e-07 8.272e-07
EOD
$f5 << EOD
6 0.799 132.3 3.595
8 1.188 26.61 4.403
12 1.938 0.2632 0.7841
16 2.674 0.0097 0.114
24 4.129 8.759e-05 0.000502
32 5.614 8.661e-06 2.09e-05
48 8.58 4.994e-07 5.198e-07
64 11.57 7.446e-08 3.813e-07
96 17.91 5.445e-09 4.233e-07
128 24.24 8.185e-10 9.297e-07
EOD
$f6 << EOD
6 0.7723 149.3 4.018
8 1.309 47.62 2.741
12 2.275 1.434 2.289
16 3.271 0.03233 0.2909
24 5.265 2.719e-05 0.0004831
32 7.227 7.074e-07 4.435e-06
48 11.17 1.199e-08 3.388e-07
64 15.15 6.79e-10 3.565e-07
96 23.58 9.389e-11 7.9e-07
128 31.83 7.611e-11 1.492e-06
EOD
$f7 << EOD
8 1.289 53.78 2.322
12 2.52 4.835 3.448
16 3.729 0.1588 0.6534
24 6.246 4.375e-05 0.00156
32 8.701 1.21e-07 1.843e-06
48 13.65 2.242e-10 3.389e-07
64 18.6 1.44e-10 6.266e-07
96 28.97 8.407e-11 1.219e-06
128 39.35 5.437e-11 1.777e-06
EOD
set terminal png size 1700,750
set output 'work-precision-elliptical.png'
set multiplot layout 1,2 title 'work-precision, elliptical: 0-90 deg at 1 deg output; CPU time of the solve (median)'
set logscale xy
set format x '%g'
set format y '%.0e'
set grid
set xlabel 'CPU time (ms)'
set ylabel 'largest relative torque error'
unset key
unset label
set label 'paper' at 0.7118,24.65 offset 1,0.6 front
set label 'converged' at 13.65,2.242e-10 offset 1,0.6 front
plot $f0 using 2:3 with linespoints lc rgb '#1f77b4' lw 1 pt 6 ps 1.2 title 'uniform p=3 q=4', \
     $f1 using 2:3 with linespoints lc rgb '#2ca02c' lw 1 pt 6 ps 1.2 title 'uniform p=4 q=5', \
     $f2 using 2:3 with linespoints lc rgb '#d62728' lw 1 pt 6 ps 1.2 title 'uniform p=5 q=6', \
     $f3 using 2:3 with linespoints lc rgb '#9467bd' lw 1 pt 6 ps 1.2 title 'uniform p=6 q=7', \
     $f4 using 2:3 with linespoints lc rgb '#1f77b4' lw 2 pt 7 ps 1.2 title 'graded p=3 q=4', \
     $f5 using 2:3 with linespoints lc rgb '#2ca02c' lw 2 pt 7 ps 1.2 title 'graded p=4 q=5', \
     $f6 using 2:3 with linespoints lc rgb '#d62728' lw 2 pt 7 ps 1.2 title 'graded p=5 q=6', \
     $f7 using 2:3 with linespoints lc rgb '#9467bd' lw 2 pt 7 ps 1.2 title 'graded p=6 q=7'
set ylabel 'largest error of Delta and delta (mm)'
set key outside right top font ',9'
unset label
set label 'paper' at 0.7118,4.797 offset 1,0.6 front
set label 'converged' at 13.65,3.389e-07 offset 1,0.6 front
plot $f0 using 2:4 with linespoints lc rgb '#1f77b4' lw 1 pt 6 ps 1.2 title 'uniform p=3 q=4', \
     $f1 using 2:4 with linespoints lc rgb '#2ca02c' lw 1 pt 6 ps 1.2 title 'uniform p=4 q=5', \
     $f2 using 2:4 with linespoints lc rgb '#d62728' lw 1 pt 6 ps 1.2 title 'uniform p=5 q=6', \
     $f3 using 2:4 with linespoints lc rgb '#9467bd' lw 1 pt 6 ps 1.2 title 'uniform p=6 q=7', \
     $f4 using 2:4 with linespoints lc rgb '#1f77b4' lw 2 pt 7 ps 1.2 title 'graded p=3 q=4', \
     $f5 using 2:4 with linespoints lc rgb '#2ca02c' lw 2 pt 7 ps 1.2 title 'graded p=4 q=5', \
     $f6 using 2:4 with linespoints lc rgb '#d62728' lw 2 pt 7 ps 1.2 title 'graded p=5 q=6', \
     $f7 using 2:4 with linespoints lc rgb '#9467bd' lw 2 pt 7 ps 1.2 title 'graded p=6 q=7'
unset multiplot
