$f0 << EOD
6 0.7085 0.361 6.903
8 0.9558 0.1378 3.41
12 1.359 0.05163 1.445
16 1.822 0.02919 0.8088
24 2.732 0.01644 0.432
32 3.685 0.01185 0.3049
48 5.563 0.007713 0.1959
64 7.428 0.005735 0.145
96 11.85 0.003794 0.09553
EOD
$f1 << EOD
6 0.7246 0.09116 3.199
8 1.08 0.08174 2.543
12 1.648 0.03398 1.05
16 2.287 0.01884 0.555
24 3.549 0.01008 0.2726
32 4.851 0.007174 0.1875
48 7.406 0.004657 0.1192
64 9.998 0.003464 0.088
96 15.62 0.002293 0.05791
EOD
$f2 << EOD
6 0.6975 0.1024 3.56
8 0.9888 0.08407 2.611
12 1.495 0.03445 1.076
16 2.029 0.01858 0.5577
24 3.133 0.009647 0.2645
32 4.235 0.006814 0.1796
48 6.524 0.00441 0.1134
64 8.694 0.003279 0.08357
96 13.67 0.002171 0.05493
EOD
$f3 << EOD
6 0.6585 4.886e-06 0.02159
8 1.118 0.06946 1.969
12 1.961 0.02691 0.8408
16 2.804 0.01362 0.425
24 4.569 0.006518 0.1877
32 6.241 0.004491 0.123
48 9.727 0.002878 0.07583
64 13.15 0.002137 0.05546
96 20.51 0.001414 0.03622
EOD
$f4 << EOD
8 0.8982 0.06428 1.952
12 1.536 0.02688 0.8295
16 2.204 0.01401 0.4298
24 3.474 0.007048 0.2011
32 4.786 0.004928 0.1346
48 7.346 0.003175 0.0837
64 9.761 0.002359 0.06127
96 15.4 0.001561 0.04001
EOD
$f5 << EOD
8 1.063 0.01716 0.8492
12 2.165 0.01985 0.6655
16 3.259 0.01028 0.3321
24 5.404 0.004833 0.141
32 7.505 0.003289 0.09056
48 11.8 0.002097 0.0553
64 16.05 0.001556 0.04039
96 25.14 0.00103 0.02637
EOD
$f6 << EOD
8 0.8602 0.00158 0.1101
12 1.578 0.01657 0.4794
16 2.281 0.01006 0.2799
24 3.677 0.005563 0.1462
32 5.125 0.003975 0.1022
48 7.966 0.002588 0.06558
64 10.84 0.001927 0.04861
96 17.03 0.001277 0.0321
EOD
$f7 << EOD
6 0.6765 0.001288 0.5067
8 0.9085 7.055e-05 0.04597
12 1.376 4.198e-06 0.0009152
16 1.836 9.084e-07 0.0001395
24 2.762 1.31e-07 1.767e-05
32 3.768 3.593e-08 4.743e-06
48 5.596 6.19e-09 8.113e-07
64 7.468 1.833e-09 2.391e-07
96 11.66 3.391e-10 4.773e-08
EOD
$f8 << EOD
6 0.6998 0.0006295 0.648
8 1.013 1.654e-05 0.02543
12 1.65 7.977e-08 9.97e-05
16 2.27 3.251e-09 3.707e-06
24 3.5 5.61e-11 6.433e-08
32 4.867 3.841e-12 8.32e-09
48 7.32 1.304e-13 1.102e-08
64 9.826 8.821e-14 8.857e-09
96 15.32 2.274e-13 1.733e-08
EOD
$f9 << EOD
6 0.6961 0.0005908 0.6283
8 0.9412 1.511e-05 0.02321
12 1.509 7.531e-08 9.482e-05
16 2.063 3.082e-09 3.529e-06
24 3.147 5.328e-11 5.881e-08
32 4.261 3.646e-12 7.83e-09
48 6.378 1.243e-13 6.81e-09
64 8.571 1.181e-13 1.283e-08
96 13.43 1.345e-13 2.858e-08
EOD
$f10 << EOD
6 0.661 4.886e-06 0.02159
8 1.093 1.502e-07 0.001421
12 1.958 3.808e-11 3.371e-07
16 2.778 7.393e-13 7.274e-09
24 4.455 6.175e-14 5.611e-09
32 6.148 3.623e-14 4.914e-09
48 9.503 8.054e-14 8.147e-09
64 12.88 1.053e-13 4.143e-08
96 20.69 1.262e-13 2.169e-07
EOD
$f11 << EOD
8 0.9169 1.417e-07 0.001264
12 1.571 3.773e-11 3.207e-07
16 2.192 7.689e-13 7.394e-09
24 3.45 6.039e-14 5.312e-09
32 4.717 5.903e-14 9.071e-09
48 7.187 1.642e-13 8.779e-09
64 9.737 1.441e-13 1.816e-08
96 15.66 1.942e-13 1.126e-07
EOD
$f12 << EOD
8 1.064 2.041e-08 0.0003627
12 2.16 3.458e-12 6.226e-08
16 3.227 1.764e-14 3.307e-09
24 5.432 4.302e-14 7.304e-09
32 7.493 4.288e-14 7.92e-09
48 12.06 1.227e-13 8.401e-09
64 16.47 1.037e-13 3.938e-08
96 26.05 3.097e-13 4.302e-08
EOD
$f13 << EOD
8 0.9098 4.473e-08 0.0002089
12 1.66 4.156e-12 1.964e-08
16 2.38 1.198e-13 3.899e-09
24 3.843 6.31e-14 5.718e-09
32 5.292 4.139e-14 9.722e-09
48 8.161 7.979e-14 1.182e-08
64 10.83 1.343e-13 4.518e-08
96 17.19 1.76e-13 9.056e-08
EOD
$f14 << EOD
4 1016 0.0002647 0.01033
8 2015 0.0004465 0.01274
16 2368 0.0004588 0.01371
32 4524 0.0004602 0.01379
64 9684 0.0004547 0.0136
EOD
set terminal png size 1700,750
set output 'work-precision-leaf.png'
set multiplot layout 1,2 title 'work-precision, leaf: 0-90 deg at 1 deg output; CPU time of the solve (median)'
set logscale xy
set format x '%g'
set format y '%.0e'
set grid
set xlabel 'CPU time (ms)'
set ylabel 'largest relative torque error'
unset key
unset label
set label 'paper' at 0.7085,0.361 offset 1,0.6 front
set label 'converged' at 2.192,7.689e-13 offset 1,0.6 front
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
     $f13 using 2:3 with linespoints lc rgb '#9467bd' lw 2 pt 5 ps 1.2 title 'graded p=6 q=4', \
     $f14 using 2:3 with linespoints lc rgb 'black' lw 2 pt 9 ps 1.5 title 'CalculiX B32R'
set ylabel 'largest error of Delta and delta (mm)'
set key outside right top font ',9'
unset label
set label 'paper' at 0.7085,6.903 offset 1,0.6 front
set label 'converged' at 2.192,7.394e-09 offset 1,0.6 front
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
     $f13 using 2:4 with linespoints lc rgb '#9467bd' lw 2 pt 5 ps 1.2 title 'graded p=6 q=4', \
     $f14 using 2:4 with linespoints lc rgb 'black' lw 2 pt 9 ps 1.5 title 'CalculiX B32R'
unset multiplot
