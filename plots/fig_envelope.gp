# fig_envelope.gp — envelopes of the deck along x (README "Code checks"): the largest and smallest
# vertical displacement of every girder node, and the peak of its vertical acceleration, raw and
# low-passed at the EN 1990 A2.4.4.2.1 cut-off (summary.yaml, deck_filter). Needs envelope.csv
# columns x_m, disp_max_m, disp_min_m, acc_peak_m_s2, acc_lp_peak_m_s2.
load plots."/common.gp"
set output dir."/fig_envelope.png"
set multiplot layout 2,1 title "Deck envelopes over the whole run (displacement positive downward)"
set xlabel "position along the girder x (m)"
set ylabel "displacement v (mm)"
plot dir."/envelope.csv" using 1:(1000*column("disp_max_m")) with lines lc rgb "#1f77b4" title "max v", \
     dir."/envelope.csv" using 1:(1000*column("disp_min_m")) with lines lc rgb "#ff7f0e" title "min v"
set ylabel "peak |acceleration| (m/s^2)"
plot dir."/envelope.csv" using 1:(column("acc_peak_m_s2")) with lines lc rgb "#d62728" title "raw", \
     dir."/envelope.csv" using 1:(column("acc_lp_peak_m_s2")) with lines lc rgb "#2ca02c" title "low-passed (EN 1990 cut-off)"
unset multiplot
