## (f) point target: the point's path in the image, its initial and desired
## positions (@U0@, @V0@) and (@UD@, @VD@) in pixels, in an image of
## @WIDTH@ x @HEIGHT@ pixels (v down, as in the image).
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block.
set title @TITLE@.': the point in the image' noenhanced
set xlabel 'u (pixels)'
set ylabel 'v (pixels)'
set xrange [0:@WIDTH@]
set yrange [@HEIGHT@:0]
set size ratio -1
plot @DATA@ using 18:19 with lines lw 2 title 'path', '+' using (@U0@):(@V0@) every ::0::0 with points pt 7 ps 2 title 'initial', '+' using (@UD@):(@VD@) every ::0::0 with points pt 6 ps 3 lw 2 title 'desired'
