## (e) the joint velocities: m/s for q1..q3, rad/s for q4..q6.
## @TITLE@ the experiment's name, @DATA@ the trace's data block.
set xlabel 'frame'
set title '@TITLE@: joint velocities' noenhanced
set ylabel 'm/s, rad/s'
plot @DATA@ using 1:12 with lines lw 2 title 'dq1 (m/s)', @DATA@ using 1:13 with lines lw 2 title 'dq2 (m/s)', @DATA@ using 1:14 with lines lw 2 title 'dq3 (m/s)', @DATA@ using 1:15 with lines lw 2 title 'dq4 (rad/s)', @DATA@ using 1:16 with lines lw 2 title 'dq5 (rad/s)', @DATA@ using 1:17 with lines lw 2 title 'dq6 (rad/s)'
