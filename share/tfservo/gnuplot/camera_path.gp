## (g) the camera centre's path in the robot base frame (mm, columns
## 20-22), coloured by frame, with its start and its end (row @LAST@).
## The base's z axis points down: the height -z goes up the plot.
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block.
set title @TITLE@.': camera path in the robot base frame' noenhanced
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set zlabel 'height -z (mm)' rotate
set view 60, 30
set view equal xy
set xyplane relative 0
set cblabel 'frame'
set cbrange [0:*]
splot @DATA@ using 20:21:(-$22):1 with lines lw 2 lc palette title 'camera centre', @DATA@ using 20:21:(-$22) every ::0::0 with points pt 7 ps 1.5 lc 'blue' title 'start', @DATA@ using 20:21:(-$22) every ::@LAST@::@LAST@ with points pt 7 ps 1.5 lc 'red' title 'end'
