## One figure drawn into one file: @TERMINAL@ is pngcairo or svg, @OUTPUT@
## the file name (NAME.png, NAME.svg) as a quoted gnuplot string, @FIGURE@ the figure's own template
## (error-point.gp, cost.gp, ...) filled in, @HEIGHT@ its height in pixels.
reset
set terminal @TERMINAL@ size 900,@HEIGHT@ enhanced font 'Sans,11'
set output @OUTPUT@
set grid
set key outside right top
@FIGURE@
unset output
