## (a) line target: rho - rho* in pixels and theta - theta* in degrees.
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block.
set xlabel 'frame'
set title @TITLE@.': errors rho - rho* and theta - theta*' noenhanced
set ylabel 'rho - rho* (pixels)'
set y2label 'theta - theta* (deg)'
set ytics nomirror
set y2tics
plot @DATA@ using 1:2 with lines lw 2 title 'rho - rho* (px)', @DATA@ using 1:3 axes x1y2 with lines lw 2 title 'theta - theta* (deg)'
