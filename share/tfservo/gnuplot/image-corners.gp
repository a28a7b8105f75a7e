## (f) corners target: the 4 corners' paths in the image, their initial and
## desired positions (@U0_i@, @V0_i@) and (@UD_i@, @VD_i@) in pixels, in an
## image of @WIDTH@ x @HEIGHT@ pixels (v down, as in the image).
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block.
set title @TITLE@.': the corners in the image' noenhanced
set xlabel 'u (pixels)'
set ylabel 'v (pixels)'
set xrange [0:@WIDTH@]
set yrange [@HEIGHT@:0]
set size ratio -1
plot @DATA@ using 18:19 with lines lw 2 lc 1 title 'path', '+' using (@U0_1@):(@V0_1@) every ::0::0 with points pt 7 ps 2 lc 1 title 'initial', '+' using (@UD_1@):(@VD_1@) every ::0::0 with points pt 6 ps 3 lw 2 lc 1 title 'desired', \
     @DATA@ using 24:25 with lines lw 2 lc 2 notitle, '+' using (@U0_2@):(@V0_2@) every ::0::0 with points pt 7 ps 2 lc 2 notitle, '+' using (@UD_2@):(@VD_2@) every ::0::0 with points pt 6 ps 3 lw 2 lc 2 notitle, \
     @DATA@ using 26:27 with lines lw 2 lc 3 notitle, '+' using (@U0_3@):(@V0_3@) every ::0::0 with points pt 7 ps 2 lc 3 notitle, '+' using (@UD_3@):(@VD_3@) every ::0::0 with points pt 6 ps 3 lw 2 lc 3 notitle, \
     @DATA@ using 28:29 with lines lw 2 lc 4 notitle, '+' using (@U0_4@):(@V0_4@) every ::0::0 with points pt 7 ps 2 lc 4 notitle, '+' using (@UD_4@):(@VD_4@) every ::0::0 with points pt 6 ps 3 lw 2 lc 4 notitle
