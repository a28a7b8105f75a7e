## (c) the normalized joint positions (q - q_end) / (q_max - q_end), with
## (secondary = thresholds) the activation thresholds +-(1 - 2 rho) of eq. (15).
## @TITLE@ the experiment's name (a quoted gnuplot string), @DATA@ the trace's data block,
## @JOINT_CURVES@ one curve per joint of the robot (Plots.cpp: jointCurves),
## @THRESHOLD_CURVES@ the thresholds' two curves after a comma, or nothing.
set xlabel 'frame'
set title @TITLE@.': distance from the joint limits' noenhanced
set ylabel '(q - q_{end}) / (q_{max} - q_{end})'
set yrange [-1.05:1.05]
plot @JOINT_CURVES@@THRESHOLD_CURVES@
