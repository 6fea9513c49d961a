$f0 << EOD
6 2.255 12.61 1.905
7 2.36 1.001 0.7001
9 3.182 1.56 1.386
13 4.267 0.1379 0.4506
17 5.264 0.06371 0.523
25 7.349 0.02665 0.3341
33 9.704 0.01567 0.1991
49 14.23 0.008686 0.1079
65 18.49 0.006179 0.07668
97 27.91 0.003995 0.04998
EOD
$f1 << EOD
7 2.734 1.186 0.5068
9 3.636 0.475 1.837
13 5.317 0.09315 0.6165
17 6.579 0.04777 0.5491
25 9.358 0.0195 0.2738
33 12.35 0.01076 0.1575
49 18.53 0.005544 0.08339
65 25.28 0.003856 0.0589
97 38.17 0.002468 0.03845
EOD
$f2 << EOD
7 2.663 0.3687 0.4445
9 3.45 0.4883 2.212
13 5.058 0.09515 0.6138
17 5.945 0.04895 0.554
25 8.472 0.01989 0.2787
33 11.13 0.01076 0.1587
49 16.6 0.005385 0.08244
65 22.15 0.003702 0.05788
97 33.54 0.002354 0.03775
EOD
$f3 << EOD
7 3.007 3.277 3.202
9 3.938 0.3288 1.295
13 6.215 0.07905 0.6935
17 8.002 0.0387 0.4851
25 11.92 0.01549 0.2362
33 16.22 0.008163 0.1363
49 25.15 0.003869 0.0703
65 33.66 0.002584 0.04949
97 46.2 0.001608 0.03233
EOD
$f4 << EOD
7 2.757 0.1826 3.143
9 3.435 0.1767 0.9198
13 5.293 0.07912 0.8022
17 6.622 0.03795 0.5199
25 9.766 0.01514 0.2355
33 13.34 0.008228 0.1354
49 19.8 0.004115 0.07127
65 26.46 0.002805 0.05041
97 36.14 0.001761 0.03293
EOD
$f5 << EOD
7 3.016 0.3553 9.022
9 4.473 0.3781 1.623
13 7.058 0.05809 0.5996
17 9.724 0.03189 0.396
25 14.32 0.0127 0.211
33 19.99 0.00649 0.1222
49 30.52 0.002955 0.06374
65 41.28 0.001943 0.04556
97 65.53 0.0012 0.02988
EOD
$f6 << EOD
9 3.887 0.06291 1.563
13 5.368 0.02628 0.5422
17 7.527 0.01819 0.3426
25 10.86 0.009011 0.1812
33 15.19 0.005449 0.1131
49 22.83 0.003044 0.06548
65 30.55 0.002165 0.04752
97 48.76 0.001402 0.03115
EOD
$f7 << EOD
7 2.147 72.71 1.327
9 2.765 0.9614 4.52
13 3.858 0.09049 1.089
17 4.822 0.01445 0.2855
25 7.017 0.0007363 0.02196
33 9.203 0.0001014 0.003312
49 13.73 7.501e-06 0.000255
65 18.22 1.337e-06 4.401e-05
97 27.5 1.403e-07 4.105e-06
EOD
$f8 << EOD
9 2.729 0.07627 4.631
13 4.201 0.01422 0.4671
17 5.621 0.001293 0.08481
25 8.659 1.502e-05 0.001364
33 11.63 8.107e-07 6.879e-05
49 17.67 1.978e-08 1.482e-06
65 23.88 1.858e-09 1.521e-07
97 36.66 9.009e-11 1.928e-08
EOD
$f9 << EOD
9 2.387 0.01448 1.27
13 3.961 0.01188 0.3202
17 5.221 0.001222 0.06806
25 7.921 1.437e-05 0.001318
33 10.56 7.798e-07 6.81e-05
49 16.03 1.912e-08 1.471e-06
65 21.84 1.809e-09 1.532e-07
97 33.35 8.86e-11 1.756e-08
EOD
$f10 << EOD
13 4.472 0.003662 0.08513
17 6.477 0.0003948 0.01254
25 10.76 1.191e-06 5.95e-05
33 14.87 1.872e-08 1.09e-06
49 23.05 1.245e-10 2.186e-08
65 31.41 5.117e-12 1.161e-08
97 50.23 2.141e-13 1.294e-08
EOD
$f11 << EOD
13 3.993 0.002833 0.06319
17 5.666 0.0002612 0.01567
25 9.047 1.202e-06 3.646e-05
33 12.36 1.946e-08 7.822e-07
41 17.1 1.156e-09 1.104e-07
49 18.77 1.344e-10 2.269e-08
65 25.38 5.641e-12 1.243e-08
97 40.53 1.355e-13 1.28e-08
EOD
$f12 << EOD
13 4.164 0.00256 0.08258
17 6.909 0.0001974 0.01083
25 12.45 2.25e-07 2.765e-05
33 17.71 1.288e-09 3.571e-07
49 29.14 1.683e-12 1.282e-08
65 39.65 9.361e-14 1.188e-08
97 64.55 1.934e-13 1.063e-08
EOD
$f13 << EOD
17 5.965 0.0001304 0.01768
25 9.752 1.944e-07 2.898e-05
33 14.22 6.822e-10 2.471e-07
49 24.45 4.928e-12 1.371e-08
65 31.77 4.204e-13 1.052e-08
97 50.74 1.737e-13 1.272e-08
EOD
set terminal png size 1700,750
set output 'work-precision-solid-cross.png'
set multiplot layout 1,2 title 'work-precision, solid-cross: 0-90 deg at 1 deg output; CPU time of the solve (median)'
set logscale xy
set format x '%g'
set format y '%.0e'
set grid
set xlabel 'CPU time (ms)'
set ylabel 'largest relative torque error'
unset key
unset label
set label 'paper' at 2.255,12.61 offset 1,0.6 front
set label 'converged' at 17.1,1.156e-09 offset 1,0.6 front
plot $f0 using 2:3 with linespoints lc rgb '#1f77b4' lw 1 pt 6 ps 1.2 title 'uniform p=3 q=4', \
     $f1 using 2:3 with linespoints lc rgb '#2ca02c' lw 1 pt 6 ps 1.2 title 'uniform p=4 q=5', \
     $f2 using 2:3 with linespoints lc rgb '#2ca02c' lw 1 pt 4 ps 1.2 title 'uniform p=4 q=4', \
     $f3 using 2:3 with linespoints lc rgb '#d62728' lw 1 pt 6 ps 1.2 title 'uniform p=5 q=6', \
     $f4 using 2:3 with linespoints lc rgb '#d62728' lw 1 pt 4 ps 1.2 title 'uniform p=5 q=4', \
     $f5 using 2:3 with linespoints lc rgb '#9467bd' lw 1 pt 6 ps 1.2 title 'uniform p=6 q=7', \
     $f6 using 2:3 with linespoints lc rgb '#9467bd' lw 1 pt 4 ps 1.2 title 'uniform p=6 q=4', \
     $f7 using 2:3 with linespoints lc rgb '#1f77b4' lw 2 pt 7 ps 1.2 title 'graded p=3 q=4', \
     $f8 using 2:3 with linespoints lc rgb '#2ca02c' lw 2 pt 7 ps 1.2 title 'graded p=4 q=5', \
     $f9 using 2:3 with linespoints lc rgb '#2ca02c' lw 2 pt 5 ps 1.2 title 'graded p=4 q=4', \
     $f10 using 2:3 with linespoints lc rgb '#d62728' lw 2 pt 7 ps 1.2 title 'graded p=5 q=6', \
     $f11 using 2:3 with linespoints lc rgb '#d62728' lw 2 pt 5 ps 1.2 title 'graded p=5 q=4', \
     $f12 using 2:3 with linespoints lc rgb '#9467bd' lw 2 pt 7 ps 1.2 title 'graded p=6 q=7', \
     $f13 using 2:3 with linespoints lc rgb '#9467bd' lw 2 pt 5 ps 1.2 title 'graded p=6 q=4'
set ylabel 'largest error of Delta and delta (mm)'
set key outside right top font ',9'
unset label
set label 'paper' at 2.255,1.905 offset 1,0.6 front
set label 'converged' at 17.1,1.104e-07 offset 1,0.6 front
plot $f0 using 2:4 with linespoints lc rgb '#1f77b4' lw 1 pt 6 ps 1.2 title 'uniform p=3 q=4', \
     $f1 using 2:4 with linespoints lc rgb '#2ca02c' lw 1 pt 6 ps 1.2 title 'uniform p=4 q=5', \
     $f2 using 2:4 with linespoints lc rgb '#2ca02c' lw 1 pt 4 ps 1.2 title 'uniform p=4 q=4', \
     $f3 using 2:4 with linespoints lc rgb '#d62728' lw 1 pt 6 ps 1.2 title 'uniform p=5 q=6', \
     $f4 using 2:4 with linespoints lc rgb '#d62728' lw 1 pt 4 ps 1.2 title 'uniform p=5 q=4', \
     $f5 using 2:4 with linespoints lc rgb '#9467bd' lw 1 pt 6 ps 1.2 title 'uniform p=6 q=7', \
     $f6 using 2:4 with linespoints lc rgb '#9467bd' lw 1 pt 4 ps 1.2 title 'uniform p=6 q=4', \
     $f7 using 2:4 with linespoints lc rgb '#1f77b4' lw 2 pt 7 ps 1.2 title 'graded p=3 q=4', \
     $f8 using 2:4 with linespoints lc rgb '#2ca02c' lw 2 pt 7 ps 1.2 title 'graded p=4 q=5', \
     $f9 using 2:4 with linespoints lc rgb '#2ca02c' lw 2 pt 5 ps 1.2 title 'graded p=4 q=4', \
     $f10 using 2:4 with linespoints lc rgb '#d62728' lw 2 pt 7 ps 1.2 title 'graded p=5 q=6', \
     $f11 using 2:4 with linespoints lc rgb '#d62728' lw 2 pt 5 ps 1.2 title 'graded p=5 q=4', \
     $f12 using 2:4 with linespoints lc rgb '#9467bd' lw 2 pt 7 ps 1.2 title 'graded p=6 q=7', \
     $f13 using 2:4 with linespoints lc rgb '#9467bd' lw 2 pt 5 ps 1.2 title 'graded p=6 q=4'
unset multiplot
