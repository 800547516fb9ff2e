#!/bin/sh
# passages_bench.sh — the wall time of a monitoring campaign run passage after passage, with
# -j 2 (two fits at once after the reference period) and on three MPI ranks (README
# "Monitoring: the passage runner"): the shipped campaign's 60 passages (the 25 of the
# reference period, which run in turn whatever the options, and 35 charted) over a finer copy of
# its beam (0.25 m elements, dt 1 ms: about 40 times the shipped one's work per run), so that
# a fit costs seconds.  Every way must give the same passages.csv byte for byte: checked.
# Usage: sh tests/bench/passages_bench.sh REPORT; appends its section to REPORT.  Wall times
# are the whole process's (/usr/bin/time); nothing asserts on them.
set -u
report=$1
dir=${TMPDIR:-/tmp}/ttbi-passages-bench.$$
mkdir -p "$dir"
trap 'rm -rf "$dir"' EXIT
here=$(pwd)

sed -e 's/element_length_m: 1.0/element_length_m: 0.25/' -e 's/dt_s: 2.0e-3/dt_s: 1.0e-3/' \
    cases/monitoring/beam.yaml >"$dir/beam.yaml"
cat cases/monitoring/passages.csv |
    sed -e "s|,axles/|,$here/cases/monitoring/axles/|" \
        -e "s|,records/|,$here/cases/monitoring/records/|" >"$dir/passages.csv"
sed -e "s|^case: .*|case: beam.yaml|" -e "s|^passages: .*|passages: passages.csv|" \
    cases/monitoring/campaign.yaml >"$dir/campaign.yaml"

run() { # LABEL PREFIX OPTIONS: one row
    label=$1 prefix=$2 options=$3
    /usr/bin/time -o "$dir/time-$label" -f "%e %U" $prefix ./build/ttbi passages \
        "$dir/campaign.yaml" -o "$dir/$label" $options >/dev/null 2>&1
    set -- $(tail -1 "$dir/time-$label")
    runs=$(awk -F, 'NR > 1 { n += $6 } END { print n }' "$dir/$label/passages.csv")
    same=yes
    [ -f "$dir/in-turn/passages.csv" ] &&
        ! cmp -s "$dir/in-turn/passages.csv" "$dir/$label/passages.csv" && same=NO
    printf '| %s | %s | %s | %s | %s |\n' "$label" "$runs" "$1" "$2" "$same"
}

mpi="env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader \
mpirun --oversubscribe -np 3"
{
    echo
    echo "## Monitoring campaign: 60 passages of a finer beam ($(nproc) cores)"
    echo
    echo "| how | runs | wall s | user CPU s | passages.csv as in turn |"
    echo "|---|---|---|---|---|"
    run in-turn "" "-j 1"
    run j2 "" "-j 2"
    run mpi-np3 "$mpi" "--mpi"
} | tee -a "$report"
