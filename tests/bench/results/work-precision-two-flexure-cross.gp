$f0 << EOD
6 1.615 0.7366 15.84
8 2.209 0.3277 10.94
12 3.371 0.1135 4.589
16 4.232 0.05817 2.566
24 6.084 0.02388 1.112
32 7.894 0.01395 0.6169
48 11.72 0.007989 0.3262
64 15.69 0.005793 0.2311
96 23.97 0.003799 0.1499
EOD
$f1 << EOD
6 1.592 0.1474 5.708
8 2.271 0.1926 6.888
12 3.584 0.06682 3.032
16 4.969 0.03627 1.725
24 7.654 0.01606 0.7844
32 10.11 0.009113 0.4243
48 15.08 0.004931 0.2066
64 20.34 0.003523 0.1421
96 31.86 0.002299 0.09105
EOD
$f2 << EOD
6 1.458 0.1093 6.827
8 2.128 0.1972 7.074
12 3.235 0.06928 3.141
16 4.439 0.0374 1.78
24 6.654 0.01627 0.8053
32 8.832 0.008992 0.4272
48 13.48 0.004722 0.2002
64 18.21 0.003347 0.1358
96 28.67 0.002177 0.08642
EOD
$f3 << EOD
6 1.424 0.007514 0.9333
8 2.425 0.09212 3.927
12 4.29 0.04711 2.159
16 6.263 0.02844 1.328
24 9.68 0.01258 0.6313
32 13.08 0.006631 0.3291
48 19.88 0.003202 0.1414
64 27.39 0.002209 0.09188
96 41.51 0.001421 0.05709
EOD
$f4 << EOD
8 2.053 0.09287 3.985
12 3.449 0.04796 2.178
16 4.861 0.0286 1.336
24 7.447 0.01254 0.6233
32 9.987 0.006788 0.3291
48 15.7 0.003449 0.1499
64 20.81 0.002418 0.1
96 36.18 0.001566 0.06288
EOD
$f5 << EOD
8 2.635 0.0331 1.402
12 5.353 0.03522 1.665
16 7.805 0.02144 1.052
24 11.79 0.009547 0.492
32 15.99 0.005077 0.2568
48 26.44 0.002387 0.107
64 38.93 0.001622 0.06795
96 58.57 0.001037 0.04171
EOD
$f6 << EOD
8 2.143 0.01614 0.4145
12 3.829 0.03144 1.489
16 5.528 0.01863 0.8938
24 8.463 0.008541 0.4031
32 11.33 0.005016 0.2256
48 18.39 0.002748 0.1137
64 23.69 0.001964 0.0787
96 35.79 0.001282 0.05059
EOD
$f7 << EOD
6 1.571 0.6444 2.339
8 2.024 0.04213 1.578
12 3.031 0.001247 0.01798
16 4.105 0.0001309 0.003041
24 6.088 7.525e-06 0.0001852
32 7.932 1.187e-06 2.424e-05
48 12.01 1.096e-07 1.628e-06
64 16.5 2.351e-08 2.851e-07
96 26.25 3.231e-09 1.063e-07
EOD
$f8 << EOD
6 1.673 0.01472 1.695
8 2.322 0.00324 1.579
12 3.623 3.304e-05 0.01501
16 4.906 1.354e-06 0.0004637
24 7.547 2.369e-08 5.618e-06
32 10.13 1.672e-09 3.509e-07
48 15.94 4.996e-11 6.016e-08
64 22.57 4.794e-12 6.176e-08
96 34.36 1.635e-13 7.12e-08
EOD
$f9 << EOD
6 1.528 0.008292 0.7893
8 2.154 0.003235 1.536
12 3.409 3.096e-05 0.0143
16 4.71 1.282e-06 0.0004498
24 7.256 2.254e-08 5.412e-06
32 9.752 1.595e-09 3.422e-07
48 15.26 4.791e-11 5.975e-08
64 20.13 4.613e-12 6.338e-08
96 30.16 2.381e-13 6.346e-08
EOD
$f10 << EOD
6 1.467 0.007514 0.9333
8 2.535 0.001435 0.2616
12 4.573 2.657e-06 0.0008457
16 6.532 2.097e-08 2.045e-07
24 9.945 7.181e-11 6.377e-08
32 13.47 2.129e-12 6.198e-08
48 20.47 1.284e-13 6.164e-08
64 27.75 1.18e-13 6.207e-08
96 42.46 8.994e-14 6.575e-08
EOD
$f11 << EOD
8 2.042 0.0008958 0.04559
12 3.431 2.805e-06 0.0007303
16 4.757 2.218e-08 8.38e-07
20 6.101 8.655e-10 9.059e-08
24 7.425 7.714e-11 6.055e-08
32 10.09 2.302e-12 6.132e-08
48 15.44 1.454e-13 6.639e-08
64 21 1.208e-13 5.743e-08
96 32.71 1.342e-13 5.979e-08
EOD
$f12 << EOD
8 2.573 0.0004561 0.01561
12 5.226 3.926e-07 0.0004827
16 7.603 8.077e-10 1.03e-06
24 11.81 5.053e-13 6.392e-08
32 17.61 9.451e-14 6.2e-08
48 26.95 1.202e-13 6.042e-08
64 34.39 9.525e-14 5.73e-08
96 53.29 1.357e-13 5.958e-08
EOD
$f13 << EOD
8 1.952 3.917e-05 0.06341
12 3.569 3.487e-07 0.0005679
16 5.257 6.589e-10 8.427e-07
24 9.042 5.021e-13 6.279e-08
32 12.74 1.162e-13 6.339e-08
48 19.65 9.864e-14 6.528e-08
64 25.73 1.08e-13 6.436e-08
96 38.7 1.322e-13 6.287e-08
EOD
$f14 << EOD
4 3755 0.006938 0.3841
8 12000 0.0007526 0.06396
16 54560 0.0001168 0.004025
32 37510 0.000187 0.002549
64 59680 0.0001694 0.00438
EOD
set terminal png size 1700,750
set output 'work-precision-two-flexure-cross.png'
set multiplot layout 1,2 title 'work-precision, two-flexure-cross: 0-90 deg at 1 deg output; CPU time of the solve (median)'
set logscale xy
set format x '%g'
set format y '%.0e'
set grid
set xlabel 'CPU time (ms)'
set ylabel 'largest relative torque error'
unset key
unset label
set label 'paper' at 1.615,0.7366 offset 1,0.6 front
set label 'converged' at 6.101,8.655e-10 offset 1,0.6 front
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
set label 'paper' at 1.615,15.84 offset 1,0.6 front
set label 'converged' at 6.101,9.059e-08 offset 1,0.6 front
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
