## (e) the joint velocities: m/s for a prismatic joint, rad/s for a revolute one;
## @VELOCITY_CURVES@ one curve per joint (Plots.cpp: jointCurves).
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block.
set xlabel 'frame'
set title @TITLE@.': joint velocities' noenhanced
set ylabel 'm/s, rad/s'
plot @VELOCITY_CURVES@
