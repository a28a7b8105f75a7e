## (a) point target: the image error P - Pd in pixels.
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block.
set xlabel 'frame'
set title @TITLE@.': error (P - Pd)' noenhanced
set ylabel 'pixels'
plot @DATA@ using 1:2 with lines lw 2 title 'x', @DATA@ using 1:3 with lines lw 2 title 'y'
