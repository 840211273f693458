# Plot columns of a `rodyn sim` CSV log against time (column 1).
#   gnuplot -e "log='out/log.csv'; cols='2 3'; out='q.svg'" scripts/plot.gnuplot
# `cols` are 1-based column numbers (see the header line of the log); the titles come from
# the header. `rodyn sim` writes its own per-run script to OUT/plots/plots.gp.
if (!exists("log")) log = 'log.csv'
if (!exists("cols")) cols = '2'
if (!exists("out")) out = 'plot.svg'
set datafile separator ','
set termoption noenhanced
set terminal svg size 960,540 dynamic background rgb 'white'
set output out
set grid
set key outside right
set xlabel 't [s]'
plot for [c in cols] log using 1:(column(int(c))) with lines title columnheader(int(c))
