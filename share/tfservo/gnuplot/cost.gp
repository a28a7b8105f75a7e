## (b) the secondary cost function h_s.
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block.
set xlabel 'frame'
set title @TITLE@.': secondary cost function h_s' noenhanced
set ylabel 'h_s'
plot @DATA@ using 1:4 with lines lw 2 title 'h_s'
