## The head of a run's plots/figures.gp: the trace's columns as an inline
## data block, so that the file redraws the figures on its own. Then
## page.gp once per figure and output format.
## Lines starting with ## are this template's comments, left out of the
## output; tfservo-plot fills the @NAME@ fields:
##   @DATA@  the data block's name          @ROWS@  its rows, one per frame
## Columns: 1 frame, 2-3 error, 4 h_s, 5-10 normalized joint positions,
## 11 q5 (deg), 12-17 joint velocities (m/s, rad/s), 18-19 image point (px),
## 20-22 the camera centre in the base frame (mm).
# tfservo figures: `gnuplot figures.gp` in this folder redraws them.
@DATA@ << EOD
@ROWS@EOD
