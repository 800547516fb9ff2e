# passages.gp — a monitoring campaign's figures (ttbi passages; README "Monitoring: the passage
# runner").  Needs DIR/passages.csv; key (the first fitted key's column) and nref (the reference
# passages) are set by ttbi plot.  Writes DIR/fig_passages.png: the fitted key against time,
# against temperature, and the EWMA control chart with its limits.
load plots."/common.gp"
set output dir."/fig_passages.png"
set terminal pngcairo size 1600,1400 enhanced font "DejaVu Sans,14" linewidth 1.5
f = dir."/passages.csv"
set multiplot layout 3,1 title sprintf("Monitoring campaign: %s", key) noenhanced
set xlabel "time"
set ylabel key noenhanced
plot f using (column("time")):(valid(lawcol) ? NaN : column(key)) with points pt 7 lc rgb "#7f7f7f" title "reference period", \
     '' using (column("time")):(valid(lawcol) ? column(key) : NaN) with points pt 7 lc rgb "#1f77b4" title "charted", \
     '' using (column("time")):(column("alarm") > 0 ? column(key) : NaN) with points pt 6 ps 2 lc rgb "#d62728" title "alarm"
set xlabel "temperature (°C)"
plot f using (column("temperature_C")):(valid(lawcol) ? NaN : column(key)) with points pt 7 lc rgb "#7f7f7f" title "reference period", \
     '' using (column("temperature_C")):(valid(lawcol) ? column(key) : NaN) with points pt 7 lc rgb "#1f77b4" title "charted", \
     '' using (column("temperature_C")):(column(key."_law")) with points pt 1 lc rgb "#2ca02c" title "law ŷ(T) (charted passages)"
set xlabel "time"
set ylabel "EWMA w of z"
set key bottom left
plot f using (column("time")):(column(key."_ewma")) with linespoints pt 7 lc rgb "#1f77b4" title "w", \
     '' using (column("time")):(column(key."_limit")) with lines lc rgb "#d62728" dt 2 title "± limit (ARL_0 500)", \
     '' using (column("time")):(-column(key."_limit")) with lines lc rgb "#d62728" dt 2 notitle
unset multiplot
