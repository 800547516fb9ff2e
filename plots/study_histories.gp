# study_histories.gp — the histories of a study's groups overlaid (paper Figs. 11–14): for each
# group of the axes (its first seed), the response at each chosen column of history.csv.
# ttbi plot DIR passes: histories (space-separated paths relative to DIR), titles (the groups'
# labels, spaces as '_'), columns (space-separated history.csv columns, e.g.
# bridge_midspan_disp_m carbody_acc_m_s2).
load plots."/common.gp"
n = words(columns)
set terminal pngcairo size 1600,380*n enhanced font "DejaVu Sans,13" linewidth 1.2
set output dir."/fig_study_histories.png"
set multiplot layout n,1 title "Histories per study point (first seed of each)"
set datafile columnheaders
set format y "%.3g"
set xlabel "time t (s)"
set key outside right top
set lmargin 14
do for [i=1:n] {
    col = word(columns, i)
    set ylabel col noenhanced
    plot for [k=1:words(histories)] dir."/".word(histories, k) using 1:(column(col)) with lines \
         title word(titles, k) noenhanced
}
unset multiplot
