## (a) corners target: the image error P - Pd of the first corner and the
## largest corner error |P - Pd|, in pixels.
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block.
set xlabel 'frame'
set title @TITLE@.': error (P - Pd), first corner and largest' noenhanced
set ylabel 'pixels'
plot @DATA@ using 1:2 with lines lw 2 title 'x (corner 1)', @DATA@ using 1:3 with lines lw 2 title 'y (corner 1)', @DATA@ using 1:23 with lines lw 2 title 'largest |P - Pd|'
