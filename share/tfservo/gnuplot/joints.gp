## (c) the normalized joint positions (q - q_end) / (q_max - q_end), with the
## activation thresholds +-@THRESHOLD@ = +-(1 - 2 rho) of eq. (15).
## @TITLE@ the experiment's name, @DATA@ the trace's data block.
set xlabel 'frame'
set title '@TITLE@: distance from the joint limits' noenhanced
set ylabel '(q - q_{end}) / (q_{max} - q_{end})'
set yrange [-1.05:1.05]
plot @DATA@ using 1:5 with lines lw 2 title 'q1', @DATA@ using 1:6 with lines lw 2 title 'q2', @DATA@ using 1:7 with lines lw 2 title 'q3', @DATA@ using 1:8 with lines lw 2 title 'q4', @DATA@ using 1:9 with lines lw 2 title 'q5', @DATA@ using 1:10 with lines lw 2 title 'q6', @THRESHOLD@ with lines dt 2 lc 'black' title 'activation thresholds', -@THRESHOLD@ with lines dt 2 lc 'black' notitle
