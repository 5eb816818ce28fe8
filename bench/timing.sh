# shellcheck shell=bash
# shellcheck disable=SC2154  # $work is set by the sourcing script
# Whole-process timing helpers for the bench scripts (sourced; they set $work first).
#   timed NAME CMD...   runs CMD, appending its wall, user and system seconds to $work/NAME.times
#   wall NAME, cpu NAME the median wall and CPU (user + system) seconds of NAME's runs
timed() {
  local name=$1
  shift
  /usr/bin/time -f '%e %U %S' -a -o "$work/$name.times" "$@"
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
wall() { awk '{ print $1 }' "$work/$1.times" | median; }
cpu() { awk '{ print $2 + $3 }' "$work/$1.times" | median; }
