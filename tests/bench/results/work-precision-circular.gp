$f0 << EOD
6 0.6788 6.751 6.262
8 0.8942 1.929 3.579
12 1.365 0.415 1.548
16 2.031 0.1212 0.8363
24 3.084 0.014 0.1773
32 4.418 0.002246 0.03228
48 6.696 0.0002068 0.00234
64 8.998 5.041e-05 0.0004744
96 13.78 8.473e-06 6.49e-05
128 18.66 2.606e-06 1.573e-05
EOD
$f1 << EOD
6 0.6892 23.34 7.984
8 1.013 1.74 3.592
12 1.752 0.3603 1.472
16 2.45 0.09147 0.7432
24 3.912 0.006857 0.1222
32 5.617 0.0005751 0.01414
48 8.567 1.184e-05 0.0002789
64 11.55 1.179e-06 1.823e-05
96 17.93 1.388e-07 4.274e-06
128 24.3 7.506e-08 3.96e-06
EOD
$f2 << EOD
6 0.7172 69.93 8.172
8 1.096 4.472 5.054
12 2.085 0.3085 1.367
16 2.956 0.08481 0.7013
24 5.052 0.005043 0.1018
32 7.191 0.0002956 0.009188
48 11.19 1.862e-06 7.122e-05
64 15.14 8.314e-08 1.138e-06
96 23.53 2.95e-08 1.782e-06
128 31.94 2.734e-08 1.702e-06
EOD
$f3 << EOD
8 1.031 10.71 6.317
12 2.302 0.2854 1.383
16 3.393 0.07976 0.6592
24 6.035 0.00454 0.0948
32 8.694 0.0002146 0.007417
48 13.63 6.165e-07 3.115e-05
64 18.63 2.264e-08 9.115e-07
96 29.02 1.79e-08 1.111e-06
128 39.62 1.739e-08 1.079e-06
EOD
$f4 << EOD
6 0.7168 37.91 8.655
8 0.9171 1.248 2.179
12 1.562 0.04348 0.3971
16 2.035 0.004135 0.02481
24 3.289 0.0004176 0.0006831
32 4.401 0.0001059 0.0001247
48 6.621 1.743e-05 2.238e-05
64 8.855 5.089e-06 6.891e-06
96 13.77 9.321e-07 1.263e-06
128 18.71 2.842e-07 3.726e-07
EOD
$f5 << EOD
6 0.7913 70 7.634
8 1.059 7.91 6.239
12 1.88 0.0983 0.8361
16 2.669 0.001975 0.04038
24 4.251 2.636e-05 0.0001403
32 5.745 2.864e-06 6.521e-06
48 8.742 1.698e-07 2.533e-07
64 11.82 2.425e-08 1.193e-07
96 18.36 9.224e-10 1.624e-07
128 24.42 3.713e-10 1.988e-07
EOD
$f6 << EOD
6 0.7346 69.93 8.172
8 1.144 17.89 7.17
12 2.134 0.3714 1.47
16 3.257 0.006119 0.1473
24 5.242 4.118e-06 6.309e-05
32 7.229 1.467e-07 9.674e-07
48 11.46 6.831e-10 1.522e-07
56 13.43 1.047e-09 1.404e-07
64 15.2 1.215e-09 1.453e-07
96 23.73 7.611e-10 1.544e-07
128 32.68 4.983e-10 2.982e-07
EOD
$f7 << EOD
8 1.196 23.28 7.07
12 2.376 1.248 3.004
16 3.826 0.02856 0.4197
24 6.35 2.038e-06 8.684e-05
32 8.883 1.106e-08 3.077e-07
48 13.96 1.564e-09 1.38e-07
64 18.57 1.014e-09 1.421e-07
96 29.34 5.365e-10 2.459e-07
128 40.24 3.466e-10 3.954e-07
EOD
set terminal png size 1700,750
set output 'work-precision-circular.png'
set multiplot layout 1,2 title 'work-precision, circular: 0-90 deg at 1 deg output; CPU time of the solve (median)'
set logscale xy
set format x '%g'
set format y '%.0e'
set grid
set xlabel 'CPU time (ms)'
set ylabel 'largest relative torque error'
unset key
unset label
set label 'paper' at 0.6788,6.751 offset 1,0.6 front
set label 'converged' at 13.43,1.047e-09 offset 1,0.6 front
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
set label 'paper' at 0.6788,6.262 offset 1,0.6 front
set label 'converged' at 13.43,1.404e-07 offset 1,0.6 front
plot $f0 using 2:4 with linespoints lc rgb '#1f77b4' lw 1 pt 6 ps 1.2 title 'uniform p=3 q=4', \
     $f1 using 2:4 with linespoints lc rgb '#2ca02c' lw 1 pt 6 ps 1.2 title 'uniform p=4 q=5', \
     $f2 using 2:4 with linespoints lc rgb '#d62728' lw 1 pt 6 ps 1.2 title 'uniform p=5 q=6', \
     $f3 using 2:4 with linespoints lc rgb '#9467bd' lw 1 pt 6 ps 1.2 title 'uniform p=6 q=7', \
     $f4 using 2:4 with linespoints lc rgb '#1f77b4' lw 2 pt 7 ps 1.2 title 'graded p=3 q=4', \
     $f5 using 2:4 with linespoints lc rgb '#2ca02c' lw 2 pt 7 ps 1.2 title 'graded p=4 q=5', \
     $f6 using 2:4 with linespoints lc rgb '#d62728' lw 2 pt 7 ps 1.2 title 'graded p=5 q=6', \
     $f7 using 2:4 with linespoints lc rgb '#9467bd' lw 2 pt 7 ps 1.2 title 'graded p=6 q=7'
unset multiplot
