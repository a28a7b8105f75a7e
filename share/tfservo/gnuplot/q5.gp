## (d) q5 in degrees and the singularity det J = cos q5 = 0 at 90 degrees.
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block.
set xlabel 'frame'
set title @TITLE@.': position of q5' noenhanced
set ylabel 'q5 (deg)'
set offsets 0, 0, 2, 2  # keep the 90 deg line off the border
plot @DATA@ using 1:11 with lines lw 2 title 'q5', 90 with lines dt 2 lc 'red' title 'singularity (90 deg)'
