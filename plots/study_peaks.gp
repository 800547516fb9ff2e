# study_peaks.gp — the peak of each response per point of a study (paper Figs. 10–14 as peaks):
# with seeds, the mean absolute maximum over the seeds with its 5th–95th percentile band and the
# extreme samples (sweep_stats.csv); without, each point's absolute maximum (sweep.csv).
# ttbi plot DIR passes: file (sweep_stats.csv or sweep.csv), seeds (1 or 0), n_axes (label
# columns 2 .. n_axes + 1), probes (space-separated "name:unit_suffix:unit"), xlabel (the
# axes' names, in the title).
load plots."/common.gp"
set output dir."/fig_study_peaks.png"
n = words(probes)
cols = n <= 3 ? n : (n <= 6 ? 3 : 4)
rows = (n + cols - 1) / cols
set terminal pngcairo size 800*cols,520*rows enhanced font "DejaVu Sans,12" linewidth 1.5
set output dir."/fig_study_peaks.png"
label(dummy) = n_axes == 1 ? strcol(2) : (n_axes == 2 ? strcol(2).", ".strcol(3) : \
               strcol(2).", ".strcol(3).", ".strcol(4))
set multiplot layout rows,cols title (seeds ? "Peak response per ".xlabel.": mean over the seeds, 5-95 % band, extremes" : "Peak response per ".xlabel) noenhanced
set datafile columnheaders
set xtics rotate by -30 noenhanced
set format y "%.3g"
set offsets 0.5, 0.5, 0, 0
set key below horizontal
do for [i=1:n] {
    p = word(probes, i)
    name = p[1:strstrt(p, ":")-1]
    rest = p[strstrt(p, ":")+1:]
    suffix = rest[1:strstrt(rest, ":")-1]
    unit = rest[strstrt(rest, ":")+1:]
    set ylabel name." (".unit.")" noenhanced
    if (seeds) {
        plot dir."/".file using 0:(column(name."_abs_max_mean_".suffix)):(column(name."_abs_max_p05_".suffix)):(column(name."_abs_max_p95_".suffix)):xtic(label(0)) \
                 with yerrorlines lc rgb "#1f77b4" pt 7 title "mean, 5-95 %", \
             "" using 0:(column(name."_abs_max_min_".suffix)) with points lc rgb "#7f7f7f" pt 1 title "min / max sample", \
             "" using 0:(column(name."_abs_max_max_".suffix)) with points lc rgb "#7f7f7f" pt 1 notitle
    } else {
        plot dir."/".file using 0:(column(name."_abs_max_".suffix)):xtic(label(0)) with linespoints lc rgb "#1f77b4" pt 7 title "absolute maximum"
    }
}
unset multiplot
