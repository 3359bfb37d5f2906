# Cost per tick against arena side and against obstacle count, from the CSV
# scripts/scale_results.sh writes. Call with -e "csv='...'; machine='...'".
# One panel per planner; solid lines are the planner's whole tick, dashed
# lines bare physics of the same obstacles, one colour per series.
set datafile separator ","
set terminal pngcairo size 1200,520 font "DejaVu Sans,11"
set logscale xy
set grid
set key top left
set ylabel "cost per tick (us)"
set format y "10^{%L}"
set yrange [1:10000]
colours = "#1f77b4 #ff7f0e #2ca02c #d62728"

# Rows of planner p where column c equals v, as "x y bare" with x column xc.
rows(p, c, v, xc) = sprintf("< awk -F, -v OFS=, 'NR > 1 && $1 == \"%s\" && $%d == %s {print $%d, $4, $5}' %s", p, c, v, xc, csv)

set output "docs/images/scaling_side.png"
set multiplot layout 1,2 title "dynav: cost per tick against arena side (".machine.")"
set xlabel "arena side (cells)"
set xrange [80:1250]
set xtics (100, 200, 500, 1000)
do for [p in "A B"] {
  set title "planner ".p." (dashed: bare physics)"
  plot for [i=1:4] rows(p, 3, word("5 50 200 1000", i), 2) using 1:2 with linespoints lw 2 pt 7 \
         lc rgb word(colours, i) title word("5 50 200 1000", i)." obstacles", \
       for [i=1:4] rows(p, 3, word("5 50 200 1000", i), 2) using 1:3 with lines dt 2 lw 1.5 \
         lc rgb word(colours, i) notitle
}
unset multiplot

set output "docs/images/scaling_obstacles.png"
set multiplot layout 1,2 title "dynav: cost per tick against obstacle count (".machine.")"
set xlabel "obstacles"
set xrange [4:1250]
set xtics (5, 50, 200, 1000)
do for [p in "A B"] {
  set title "planner ".p." (dashed: bare physics)"
  plot for [i=1:4] rows(p, 2, word("100 200 500 1000", i), 3) using 1:2 with linespoints lw 2 pt 7 \
         lc rgb word(colours, i) title word("100 200 500 1000", i)." x ".word("100 200 500 1000", i), \
       for [i=1:4] rows(p, 2, word("100 200 500 1000", i), 3) using 1:3 with lines dt 2 lw 1.5 \
         lc rgb word(colours, i) notitle
}
unset multiplot
